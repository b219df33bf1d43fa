#include "tessera/renderer/lights.h"

#include "tessera/imageio/quiet_stderr.h"
#include "tessera/imageio/image_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace tessera::renderer {
namespace {

glm::vec2 DirectionToLatLong(const glm::vec3& d) {
    float theta = std::acos(std::clamp(d.y, -1.0f, 1.0f));
    float phi = std::atan2(d.x, -d.z);
    float u = 0.5f + phi * kInv2Pi;
    float v = theta * kInvPi;
    return {u - std::floor(u), std::clamp(v, 0.0f, 0x1.fffffep-1f)};
}

glm::vec3 LatLongToDirection(glm::vec2 uv, float* sinTheta) {
    float theta = uv.y * kPi;
    float phi = (uv.x - 0.5f) * 2.0f * kPi;
    float st = std::sin(theta);
    *sinTheta = st;
    return {st * std::sin(phi), std::cos(theta), -st * std::cos(phi)};
}

// Luminance of a triangle's emission for light selection. With an emissive texture the
// material's mean would give the dark triangles of a mesh the power of its bright ones: the
// texture is averaged over 16 stratified points of the triangle instead, with a floor of 1/16
// of the material's mean so that every emissive triangle stays selectable (detail between the
// points is then sampled less, never lost).
float TriangleEmission(const Scene& scene, const MaterialSet& materials, const Triangle& tri) {
    float mean = Luminance(materials.AverageEmission(tri.material));
    bool textured = tri.material >= 0 && tri.material < static_cast<int>(scene.materials.size()) &&
                    scene.materials[tri.material].emissiveTexture.Valid();
    if (!textured || !(mean > 0.0f)) return mean;
    constexpr int kGrid = 4;
    float sum = 0.0f;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            glm::vec2 u((i + 0.5f) / kGrid, (j + 0.5f) / kGrid);
            sum += Luminance(materials.EmittedAt(tri, SampleUniformTriangle(u), true));
        }
    return std::max(sum / (kGrid * kGrid), mean / 16.0f);
}

}  // namespace

const std::vector<std::string>& ListLightSamplers() {
    static const std::vector<std::string> names = {"auto", "bvh", "power"};
    return names;
}

bool IsLightSamplerName(const std::string& name) {
    const std::vector<std::string>& names = ListLightSamplers();
    return std::find(names.begin(), names.end(), name) != names.end();
}

// ---------------------------------------------------------------------------------------------
// Environment

void Environment::SetConstant(const glm::vec3& radiance) {
    constant_ = glm::max(radiance, glm::vec3(0.0f));
    texels_.clear();
    width_ = height_ = 0;
    active_ = MaxComponent(constant_) > 0.0f;
    meanLuminance_ = Luminance(constant_);
}

bool Environment::Load(const std::string& path, float scale, std::string* error) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        *error = path + ": environment map not found";
        return false;
    }
    imageio::QuietStderr quiet;  // libpng prints its own error lines
    std::string why;
    auto in = imageio::OpenInput(path, &why);
    if (!in) {
        *error = path + ": cannot read environment map: " + why;
        return false;
    }
    const imageio::ImageSpec& spec = in->spec();
    int w = spec.width, h = spec.height, nc = spec.nchannels;
    if (w <= 0 || h <= 0 || nc <= 0) {
        *error = path + ": empty environment map";
        return false;
    }
    // The declared size, before allocating (float texels plus the sampling tables).
    if (double(w) * h * (double(nc) + 4) * sizeof(float) > double(size_t(4) << 30)) {
        *error = path + ": environment map of " + std::to_string(w) + "x" + std::to_string(h) +
                 " texels needs more than 4 GiB";
        return false;
    }
    std::vector<float> pixels(size_t(w) * h * nc);
    if (!in->ReadImage(nc, imageio::PixelType::Float, pixels.data())) {
        *error = path + ": cannot read environment map: " + in->geterror();
        return false;
    }
    in->close();
    width_ = w;
    height_ = h;
    texels_.resize(size_t(w) * h);
    for (size_t i = 0; i < texels_.size(); ++i) {
        const float* p = &pixels[i * nc];
        glm::vec3 c = nc >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
        c *= scale;
        texels_[i] = IsFinite(c) ? glm::max(c, glm::vec3(0.0f)) : glm::vec3(0.0f);
    }
    std::vector<float> weights(texels_.size());
    double weighted = 0.0, solid = 0.0;
    for (int y = 0; y < h; ++y) {
        float sinTheta = std::sin(kPi * (y + 0.5f) / h);
        for (int x = 0; x < w; ++x) {
            float lum = Luminance(texels_[size_t(y) * w + x]);
            weights[size_t(y) * w + x] = lum * sinTheta;
            weighted += double(lum) * sinTheta;
            solid += sinTheta;
        }
    }
    distribution_ = Distribution2D(weights, w, h);
    meanLuminance_ = static_cast<float>(weighted / solid);
    active_ = meanLuminance_ > 0.0f;
    return true;
}

glm::vec3 Environment::Le(const glm::vec3& dir) const {
    if (!active_) return glm::vec3(0.0f);
    if (texels_.empty()) return constant_;
    glm::vec2 uv = DirectionToLatLong(dir);
    int x = std::min(static_cast<int>(uv.x * width_), width_ - 1);
    int y = std::min(static_cast<int>(uv.y * height_), height_ - 1);
    return texels_[size_t(y) * width_ + x];
}

glm::vec3 Environment::Sample(glm::vec2 u, glm::vec3* wi, float* pdf) const {
    if (texels_.empty()) {
        *wi = SampleUniformSphere(u);
        *pdf = UniformSpherePdf();
        return constant_;
    }
    float pdfUv;
    glm::vec2 uv = distribution_.Sample(u, &pdfUv);
    float sinTheta;
    *wi = LatLongToDirection(uv, &sinTheta);
    if (sinTheta <= 0.0f || pdfUv <= 0.0f) {
        *pdf = 0.0f;
        return glm::vec3(0.0f);
    }
    // The density of the direction as Pdf() and Le() see it (the round trip through the
    // direction can move a sample across a texel border): exactly what MIS needs.
    *pdf = Pdf(*wi);
    return Le(*wi);
}

float Environment::Pdf(const glm::vec3& wi) const {
    if (!active_) return 0.0f;
    if (texels_.empty()) return UniformSpherePdf();
    glm::vec2 uv = DirectionToLatLong(wi);
    float sinTheta = std::sin(uv.y * kPi);
    if (sinTheta <= 0.0f) return 0.0f;
    return distribution_.Pdf(uv) / (2.0f * kPi * kPi * sinTheta);
}

// ---------------------------------------------------------------------------------------------
// LightSet

bool LightSet::Build(const Scene& scene, EmbreeScene* accel, const MaterialSet& materials,
                     const LightOptions& options, std::string* error) {
    if (!IsLightSamplerName(options.sampler)) {
        std::string names;
        for (const std::string& n : ListLightSamplers()) names += (names.empty() ? "" : ", ") + n;
        *error = "unknown light sampler '" + options.sampler + "' (valid: " + names + ")";
        return false;
    }
    useBvh_ = options.sampler == "bvh";  // "auto" decides below, once the lights are known
    accel_ = accel;
    materials_ = &materials;
    lights_.clear();
    infinite_.clear();
    environmentLight_ = -1;
    sceneCenter_ = accel->Center();
    sceneRadius_ = accel->Radius();
    std::vector<float> power;
    std::vector<LightBounds> bounds;  // by light; phi = 0 for the infinite ones

    for (size_t i = 0; i < accel->Triangles().size(); ++i) {
        Triangle& tri = accel->MutableTriangle(static_cast<int>(i));
        tri.light = -1;
        if (!materials.IsEmissive(tri.material) || !(tri.area > 0.0f)) continue;
        float sides = materials.IsDoubleSided(tri.material) ? 2.0f : 1.0f;
        float p = TriangleEmission(scene, materials, tri) * tri.area * kPi * sides;
        if (!(p > 0.0f)) continue;
        Light l;
        l.type = Light::Type::Triangle;
        l.triangle = static_cast<int>(i);
        tri.light = static_cast<int>(lights_.size());
        lights_.push_back(l);
        power.push_back(p);
        LightBounds b;
        b.bounds.Extend(tri.p0);
        b.bounds.Extend(tri.p1);
        b.bounds.Extend(tri.p2);
        b.w = tri.n;
        b.phi = p;
        b.cosThetaO = 1.0f;  // one normal
        b.cosThetaE = 0.0f;  // emits over the hemisphere about it
        b.twoSided = sides > 1.0f;
        bounds.push_back(b);
    }
    for (const PunctualLight& pl : scene.lights) {
        Light l;
        glm::vec3 radiometric = glm::max(pl.color, glm::vec3(0.0f)) *
                                std::max(pl.intensity, 0.0f) / kLumensPerWatt;
        l.intensity = radiometric;
        l.position = pl.position;
        float len = glm::length(pl.direction);
        l.direction = len > 0.0f ? pl.direction / len : glm::vec3(0.0f, 0.0f, -1.0f);
        float p = 0.0f;
        switch (pl.type) {
        case PunctualLight::Type::Point:
            l.type = Light::Type::Point;
            p = 4.0f * kPi * Luminance(radiometric);
            break;
        case PunctualLight::Type::Spot: {
            l.type = Light::Type::Spot;
            float outer = std::clamp(pl.outerConeAngle, 0.0f, 0.5f * kPi);
            float inner = std::clamp(pl.innerConeAngle, 0.0f, outer);
            l.cosOuter = std::cos(outer);
            l.cosInner = std::cos(inner);
            p = 2.0f * kPi * Luminance(radiometric) * (1.0f - 0.5f * (l.cosInner + l.cosOuter));
            break;
        }
        case PunctualLight::Type::Directional:
            l.type = Light::Type::Directional;
            p = kPi * sceneRadius_ * sceneRadius_ * Luminance(radiometric);
            break;
        }
        if (!(p > 0.0f)) continue;
        LightBounds b;  // phi stays 0 for directional lights (infinite)
        if (l.type == Light::Type::Point) {
            b.bounds.Extend(l.position);
            b.phi = 4.0f * kPi * Luminance(radiometric);
            b.cosThetaO = -1.0f;  // every direction
            b.cosThetaE = 0.0f;
        } else if (l.type == Light::Type::Spot) {
            // As pbrt-v4: phi is the intensity over the sphere (comparable with a point
            // light's), the normal cone the inner cone, the falloff out to the outer cone the
            // emission angle.
            b.bounds.Extend(l.position);
            b.w = l.direction;
            b.phi = 4.0f * kPi * Luminance(radiometric);
            b.cosThetaO = l.cosInner;
            b.cosThetaE = std::cos(std::acos(l.cosOuter) - std::acos(l.cosInner));
        } else {
            infinite_.push_back(static_cast<int>(lights_.size()));
        }
        lights_.push_back(l);
        power.push_back(p);
        bounds.push_back(b);
    }
    if (!options.envmap.empty()) {
        if (!environment_.Load(options.envmap, options.envmapScale, error)) return false;
    } else {
        environment_.SetConstant(options.background);
    }
    if (environment_.Active()) {
        Light l;
        l.type = Light::Type::Environment;
        environmentLight_ = static_cast<int>(lights_.size());
        infinite_.push_back(environmentLight_);
        lights_.push_back(l);
        power.push_back(4.0f * kPi * kPi * sceneRadius_ * sceneRadius_ *
                        environment_.MeanLuminance());
        bounds.push_back(LightBounds());
    }
    power_ = Distribution1D(power);
    bvh_ = LightBvh();
    if (options.sampler == "auto") {
        // Mixed kinds of light (area, point/spot, directional, environment): bvh.
        bool kinds[4] = {false, false, false, false};
        for (const Light& l : lights_)
            kinds[l.type == Light::Type::Triangle ? 0
                  : l.type == Light::Type::Directional ? 2
                  : l.type == Light::Type::Environment ? 3
                                                       : 1] = true;
        useBvh_ = int(kinds[0]) + int(kinds[1]) + int(kinds[2]) + int(kinds[3]) >= 2;
    }
    if (useBvh_) bvh_.Build(bounds);
    return true;
}

float LightSet::InfiniteImportance(size_t i, const glm::vec3& n) const {
    const Light& l = lights_[size_t(infinite_[i])];
    if (l.type == Light::Type::Environment)
        return kPi * kPi * environment_.MeanLuminance() * (n == glm::vec3(0.0f) ? 4.0f : 1.0f);
    float c = n == glm::vec3(0.0f) ? 1.0f : std::max(0.0f, -glm::dot(n, l.direction));
    return 4.0f * kPi * Luminance(l.intensity) * c;
}

float LightSet::InfiniteShare(const glm::vec3& p, const glm::vec3& n, float* total) const {
    *total = 0.0f;
    if (infinite_.empty()) return 0.0f;
    for (size_t i = 0; i < infinite_.size(); ++i) *total += InfiniteImportance(i, n);
    if (bvh_.Empty()) return 1.0f;
    float bvh = bvh_.TotalImportance(p, n);
    if (!(*total + bvh > 0.0f)) return 0.0f;  // nothing reaches p
    return *total / (*total + bvh);
}

bool LightSet::IsInfinite(int light) const {
    if (light < 0 || light >= Count()) return false;
    Light::Type t = lights_[light].type;
    return t == Light::Type::Directional || t == Light::Type::Environment;
}

int LightSet::ChooseLight(const glm::vec3& p, const glm::vec3& nRef, float u,
                          float* pmf) const {
    *pmf = 0.0f;
    if (lights_.empty()) return -1;
    if (!useBvh_) {
        int index = power_.SampleDiscrete(u, pmf);
        return *pmf > 0.0f ? index : -1;
    }
    float total;
    const float pInfinite = InfiniteShare(p, nRef, &total);
    if (u < pInfinite) {
        // Among the infinite lights by their importance (the last one takes rounding's rest).
        float target = u / pInfinite * total, run = 0.0f;
        size_t chosen = infinite_.size();
        for (size_t i = 0; i < infinite_.size(); ++i) {
            float w = InfiniteImportance(i, nRef);
            if (!(w > 0.0f)) continue;
            chosen = i;
            run += w;
            if (target < run) break;
        }
        if (chosen == infinite_.size()) return -1;
        *pmf = pInfinite * (InfiniteImportance(chosen, nRef) / total);
        return infinite_[chosen];
    }
    if (bvh_.Empty()) return -1;
    const float bvhScale = 1.0f - pInfinite;
    float uBvh = std::min((u - pInfinite) / bvhScale, 0x1.fffffep-1f);
    float pmfBvh;
    int index = bvh_.Sample(p, nRef, uBvh, &pmfBvh);
    if (index < 0) return -1;
    *pmf = bvhScale * pmfBvh;
    return *pmf > 0.0f ? index : -1;
}

float LightSet::LightPmf(const glm::vec3& p, const glm::vec3& nRef, int light) const {
    if (light < 0 || light >= Count()) return 0.0f;
    if (!useBvh_) return power_.DiscretePmf(light);
    float total;
    const float pInfinite = InfiniteShare(p, nRef, &total);
    if (IsInfinite(light)) {
        for (size_t i = 0; i < infinite_.size(); ++i)
            if (infinite_[i] == light) {
                float w = InfiniteImportance(i, nRef);
                return w > 0.0f ? pInfinite * (w / total) : 0.0f;
            }
        return 0.0f;
    }
    return (1.0f - pInfinite) * bvh_.Pmf(p, nRef, light);
}

float LightSet::SpotFalloff(const Light& l, const glm::vec3& wFromLight) const {
    float c = glm::dot(wFromLight, l.direction);
    if (c <= l.cosOuter) return 0.0f;
    if (l.cosInner - l.cosOuter <= 1e-6f) return 1.0f;
    float t = std::clamp((c - l.cosOuter) / (l.cosInner - l.cosOuter), 0.0f, 1.0f);
    return t * t;
}

bool LightSet::Sample(const glm::vec3& p, const glm::vec3& nRef, float uLight, glm::vec2 u,
                      LightSample* ls) const {
    float pmf;
    int index = ChooseLight(p, nRef, uLight, &pmf);
    if (index < 0) return false;
    const Light& l = lights_[index];
    switch (l.type) {
    case Light::Type::Triangle: {
        const Triangle& tri = accel_->GetTriangle(l.triangle);
        glm::vec3 b = SampleUniformTriangle(u);
        glm::vec3 pl = tri.PointAt(b);
        glm::vec3 d = pl - p;
        float dist2 = glm::dot(d, d);
        if (!(dist2 > 0.0f)) return false;
        float dist = std::sqrt(dist2);
        glm::vec3 wi = d / dist;
        float cosL = -glm::dot(tri.n, wi);
        if (cosL == 0.0f) return false;
        bool front = cosL > 0.0f;
        glm::vec3 le = materials_->EmittedAt(tri, b, front);
        if (IsBlack(le)) return false;
        ls->L = le;
        ls->wi = wi;
        ls->pdf = pmf * dist2 / (std::abs(cosL) * tri.area);
        ls->pLight = pl;
        ls->pLightError = tri.PointError(b);
        ls->nLight = front ? tri.n : -tri.n;
        ls->delta = ls->infinite = false;
        return ls->pdf > 0.0f;
    }
    case Light::Type::Point:
    case Light::Type::Spot: {
        glm::vec3 d = l.position - p;
        float dist2 = glm::dot(d, d);
        if (!(dist2 > 0.0f)) return false;
        glm::vec3 wi = d / std::sqrt(dist2);
        float falloff = l.type == Light::Type::Spot ? SpotFalloff(l, -wi) : 1.0f;
        if (falloff <= 0.0f) return false;
        ls->L = l.intensity * falloff / dist2;
        ls->wi = wi;
        ls->pdf = pmf;
        ls->pLight = l.position;
        ls->pLightError = glm::vec3(0.0f);
        ls->nLight = glm::vec3(0.0f);
        ls->delta = true;
        ls->infinite = false;
        return true;
    }
    case Light::Type::Directional:
        ls->L = l.intensity;
        ls->wi = -l.direction;
        ls->pdf = pmf;
        ls->delta = ls->infinite = true;
        return true;
    case Light::Type::Environment: {
        float pdf;
        glm::vec3 wi;
        glm::vec3 le = environment_.Sample(u, &wi, &pdf);
        if (!(pdf > 0.0f) || IsBlack(le)) return false;
        ls->L = le;
        ls->wi = wi;
        ls->pdf = pmf * pdf;
        ls->delta = false;
        ls->infinite = true;
        return true;
    }
    }
    return false;
}

float LightSet::PdfTriangle(const glm::vec3& pRef, const glm::vec3& nRef, const SurfaceHit& hit,
                            const Triangle& tri) const {
    if (tri.light < 0) return 0.0f;
    glm::vec3 d = hit.p - pRef;
    float dist2 = glm::dot(d, d);
    float cosL = std::abs(glm::dot(tri.n, d)) / std::sqrt(dist2);
    if (!(cosL > 0.0f)) return 0.0f;
    return LightPmf(pRef, nRef, tri.light) * dist2 / (cosL * tri.area);
}

float LightSet::PdfEnvironment(const glm::vec3& wi) const {
    if (environmentLight_ < 0) return 0.0f;
    // The environment's selection probability does not depend on the reference point.
    return LightPmf(glm::vec3(0.0f), environmentLight_) * environment_.Pdf(wi);
}

bool LightSet::SampleEmission(float uLight, glm::vec2 uPos, glm::vec2 uDir, Ray* ray,
                              glm::vec3* n, glm::vec3* pError, glm::vec3* beta) const {
    if (lights_.empty()) return false;
    float pmf;
    int index = power_.SampleDiscrete(uLight, &pmf);
    if (!(pmf > 0.0f)) return false;
    const Light& l = lights_[index];
    *pError = glm::vec3(0.0f);
    *n = glm::vec3(0.0f);
    switch (l.type) {
    case Light::Type::Triangle: {
        const Triangle& tri = accel_->GetTriangle(l.triangle);
        glm::vec3 b = SampleUniformTriangle(uPos);
        glm::vec3 p = tri.PointAt(b);
        bool twoSided = materials_->IsDoubleSided(tri.material);
        bool front = true;
        float sideProb = 1.0f;
        if (twoSided) {
            sideProb = 0.5f;
            if (uDir.x < 0.5f) {
                front = false;
                uDir.x = uDir.x * 2.0f;
            } else {
                uDir.x = (uDir.x - 0.5f) * 2.0f;
            }
            uDir.x = std::min(uDir.x, 0x1.fffffep-1f);
        }
        glm::vec3 normal = front ? tri.n : -tri.n;
        glm::vec3 local = SampleCosineHemisphere(uDir);
        if (local.z <= 0.0f) return false;
        glm::vec3 le = materials_->EmittedAt(tri, b, front);
        if (IsBlack(le)) return false;
        ray->d = Frame::FromZ(normal).FromLocal(local);
        ray->o = p;
        *n = normal;
        *pError = tri.PointError(b);
        // Le cos / (pmf * sideProb * (1/area) * cos/pi)
        *beta = le * (kPi * tri.area / (pmf * sideProb));
        return true;
    }
    case Light::Type::Point: {
        ray->o = l.position;
        ray->d = SampleUniformSphere(uDir);
        *beta = l.intensity * (4.0f * kPi / pmf);
        return true;
    }
    case Light::Type::Spot: {
        glm::vec3 local = SampleUniformCone(uDir, l.cosOuter);
        ray->o = l.position;
        ray->d = Frame::FromZ(l.direction).FromLocal(local);
        float falloff = SpotFalloff(l, ray->d);
        if (falloff <= 0.0f) return false;
        *beta = l.intensity * falloff / (pmf * UniformConePdf(l.cosOuter));
        return true;
    }
    case Light::Type::Directional:
    case Light::Type::Environment: {
        glm::vec3 wi;  // towards the light
        glm::vec3 le;
        float pdfDir = 1.0f;
        if (l.type == Light::Type::Directional) {
            wi = -l.direction;
            le = l.intensity;
        } else {
            le = environment_.Sample(uDir, &wi, &pdfDir);
            if (!(pdfDir > 0.0f) || IsBlack(le)) return false;
        }
        // A disk of the scene's bounding radius, perpendicular to the direction, outside.
        Frame f = Frame::FromZ(wi);
        glm::vec2 d = SampleUniformDiskConcentric(uPos) * sceneRadius_;
        ray->o = sceneCenter_ + sceneRadius_ * 1.01f * wi + f.s * d.x + f.t * d.y;
        ray->d = -wi;
        *beta = le * (kPi * sceneRadius_ * sceneRadius_ / (pmf * pdfDir));
        return true;
    }
    }
    return false;
}

}  // namespace tessera::renderer
