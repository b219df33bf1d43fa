#pragma once
// Evaluates a Scene's glTF materials at ray hits: textures, normal mapping, the shading frame
// and the BSDF (bsdf.h), and the emitted radiance of emissive triangles.
//
// Emission: Le = emissiveFactor * emissiveStrength * emissiveTexture, taken as radiance in the
// renderer's units (the same units as --background). It leaves the front (counter-clockwise)
// side of a triangle, and both sides when the material is doubleSided.
// Triangles without a material (-1) get a white (base colour 1), non-metallic, roughness-1
// material.

#include <vector>

#include <glm/glm.hpp>

#include "tessera/renderer/bsdf.h"
#include "tessera/renderer/embree_scene.h"
#include "tessera/renderer/geometry.h"
#include "tessera/renderer/scene.h"

namespace tessera::renderer {

struct ShadingPoint {
    Frame frame;              // z = shading normal, on the side of the incoming ray
    Bsdf bsdf;
    glm::vec3 albedo{0.0f};   // base colour (for the albedo AOV)
    glm::vec2 uv{0.0f};
};

class MaterialSet {
  public:
    MaterialSet() = default;
    explicit MaterialSet(const Scene& scene);

    // Shading frame and BSDF at a hit.
    void Shade(const SurfaceHit& hit, const Triangle& tri, ShadingPoint* sp) const;
    // Radiance emitted at a hit towards the ray's origin (0 for non-emissive materials or the
    // back of a single-sided one).
    glm::vec3 Emitted(const SurfaceHit& hit, const Triangle& tri) const;
    // Emitted radiance at barycentrics b of triangle `tri`, leaving its front side (or back
    // side when `front` is false).
    glm::vec3 EmittedAt(const Triangle& tri, const glm::vec3& b, bool front) const;
    // True if the material can emit (non-zero emissive factor times strength).
    bool IsEmissive(int material) const;
    bool IsDoubleSided(int material) const;
    // Mean emitted radiance over the material (texture mean times factor times strength), for
    // light selection by power.
    glm::vec3 AverageEmission(int material) const;

  private:
    const Material& Get(int material) const {
        return material >= 0 && material < static_cast<int>(materials_.size())
                   ? materials_[material]
                   : default_;
    }
    glm::vec2 TexCoord(const Triangle& tri, const glm::vec3& b, int set) const;
    // uv: the hit's TEXCOORD_0 and TEXCOORD_1 (before the reference's transform).
    glm::vec4 Texture(const TextureRef& ref, const glm::vec2 uv[2]) const;

    // Per material (index + 1; 0 = the default material): textures used, and the BSDF when
    // it is constant over the surface.
    struct Prepared {
        bool textured = false, normalMapped = false, emissiveTextured = false;
        bool usesTexCoord1 = false;  // a surface texture (not emission) reads TEXCOORD_1
        Bsdf bsdf;
        glm::vec3 albedo{1.0f};
        glm::vec3 emission{0.0f};  // factor * strength
    };
    const Prepared& GetPrepared(int material) const {
        return material >= 0 && material < static_cast<int>(materials_.size())
                   ? prepared_[material + 1]
                   : prepared_[0];
    }

    const Scene* scene_ = nullptr;
    std::vector<Material> materials_;
    std::vector<Prepared> prepared_;
    Material default_;
    std::vector<glm::vec3> textureMean_;
};

}  // namespace tessera::renderer
