#pragma once
// Cameras: pinhole / thin-lens perspective and orthographic, from a glTF camera (looking down
// its local -Z, +Y up) or, when the file has none, a default camera (camera_setup.h) framing
// the scene's bounding box from the side its lights illuminate; --look-at and --fov
// (CameraOptions) override either.

#include <string>

#include <glm/glm.hpp>

#include "tessera/renderer/embree_scene.h"
#include "tessera/renderer/geometry.h"
#include "tessera/renderer/scene.h"
#include "tessera/samplers/point.h"

namespace tessera::renderer {

struct CameraOptions {
    int index = 0;               // into Scene::cameras
    float aperture = -1.0f;      // lens radius in scene units; < 0: the camera's own (0 = pinhole)
    float focusDistance = -1.0f; // <= 0: the camera's own, else the distance to the scene centre
    // --look-at: replaces the chosen camera's frame (eye, target, up), keeping its other values.
    bool lookAt = false;
    glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f};
    float fovDegrees = 0.0f;     // --fov: vertical field of view, overrides yfov; <= 0: keep
    // Used instead of the scene's cameras (Render() passes the lit default camera here for a
    // scene without cameras); nullptr: the scene's camera `index` or DefaultCamera.
    const Camera* camera = nullptr;
};

class RenderCamera {
  public:
    // False with *error if options.index does not name a camera of the scene, or the look-at
    // frame or field of view is degenerate.
    bool Setup(const Scene& scene, const EmbreeScene& accel, samplers::Point2i resolution,
               const CameraOptions& options, std::string* error);
    // Ray through film position pFilm (pixels, y down) with lens sample uLens. Unit direction.
    Ray Generate(samplers::Point2f pFilm, glm::vec2 uLens) const;
    // False for a pinhole or orthographic camera, whose rays ignore uLens.
    bool UsesLensSample() const { return lensRadius_ > 0.0f; }
    const Camera& Parameters() const { return camera_; }

    // pbrt-v4's Camera::Approximate_dp_dxy, the texture footprint of every hit (not only of
    // camera rays): how a surface point p with normal n moves within its tangent plane per
    // pixel step in x and y (y down the image). The camera's smallest per-pixel ray
    // differentials over the film (found in Setup; for a pinhole or thin lens the change of
    // the unit direction through the lens centre, for an orthographic camera the pixel spacing)
    // are placed on the ray towards p and intersected with the tangent plane. The result is
    // scaled by FootprintScale(samplesPerPixel): with n samples a pixel's samples are about
    // 1/sqrt(n) pixels apart, so the filter need not be wider than that (pbrt's 1/8 floor
    // keeps some filtering at high sample counts). Infinite when the plane is seen edge-on.
    void ApproximateDpDxy(const glm::vec3& p, const glm::vec3& n, int samplesPerPixel,
                          glm::vec3* dpdx, glm::vec3* dpdy) const;
    // max(1/8, 1/sqrt(samplesPerPixel)).
    static float FootprintScale(int samplesPerPixel);

  private:
    Camera camera_;
    glm::mat4 toWorld_{1.0f};
    glm::mat3 dirToWorld_{1.0f};
    float tanX_ = 1.0f, tanY_ = 1.0f, halfX_ = 1.0f, halfY_ = 1.0f;
    float lensRadius_ = 0.0f, focusDistance_ = 1.0f;
    float invWidth_ = 1.0f, invHeight_ = 1.0f;
    bool ortho_ = false;
    // For ApproximateDpDxy: world-space frame and the smallest differentials per pixel step.
    glm::vec3 eye_{0.0f}, right_{1.0f, 0.0f, 0.0f}, down_{0.0f, -1.0f, 0.0f};
    glm::vec3 forward_{0.0f, 0.0f, -1.0f};
    float minDirX_ = 0.0f, minDirY_ = 0.0f;  // perspective: change of the unit direction
    float posX_ = 0.0f, posY_ = 0.0f;        // orthographic: change of the origin
};

}  // namespace tessera::renderer
