#pragma once
// The glTF metallic-roughness surface as a BSDF: a GGX microfacet specular lobe (Smith
// height-correlated masking-shadowing, Schlick Fresnel between f0 and f90, visible-normal
// sampling) over a diffuse lobe. KHR_materials_specular and KHR_materials_ior set the
// dielectric f0 = min(((ior-1)/(ior+1))^2 * specularColor, 1) * specular and f90 = specular *
// min(1, 25 ((ior-1)/(ior+1))^2) (full f90 from ior 1.5 up, none at ior 1: no interface);
// metals use f0 = baseColor, f90 = 1; metallic mixes the two linearly as glTF prescribes.
//
// Energy: the diffuse lobe is weighted by the energy the specular lobe leaves over,
//     f_d = c/pi * (1 - E(mu_o)) (1 - E(mu_i)) / (1 - E_avg)
// (Kelemen and Szirmay-Kalos 2001), where E(mu) is the directional albedo of the dielectric
// specular lobe, tabulated at start-up. Its integral over the hemisphere is c (1 - E(mu_o)), so
// the total albedo E + c (1 - E) never exceeds 1 for c <= 1, and the BSDF stays reciprocal.
// With specular = 0 or ior = 1 (as the shipped Cornell box asks) f0 = f90 = 0: pure Lambert.
//
// Transmission (KHR_materials_transmission, KHR_materials_ior): of the dielectric part, the
// fraction `transmission` is a rough dielectric interface instead of the diffuse-plus-specular
// layer, as glTF's mix(dielectric_brdf, specular_btdf * baseColor, transmission):
//     f = (1 - tw) f_opaque(metallic / (1 - tw)) + tw f_dielectric,   tw = (1 - metallic) t,
// which keeps glTF's weights (1 - m)(1 - t) layer, (1 - m) t dielectric, m metal. f_dielectric
// is Walter et al. 2007's GGX interface with the exact dielectric Fresnel F (total internal
// reflection included): reflection F D G2 / (4 |cos_o cos_i|) and transmission, tinted by the
// base colour, (1 - F) D G2 |wi.h| |wo.h| / (|cos_o cos_i| (wi.h + wo.h / eta')^2) / eta'^2,
// where eta' is the relative IOR across the interface and the final 1 / eta'^2 is the
// radiance-transport factor (radiance is compressed entering the denser medium), so that
// f(wo, wi) / eta_o^2 = f(wi, wo) / eta_i^2 (Veach's reciprocity for refraction). Sampled by
// visible normals, then reflection with probability F. Thin-walled surfaces (no
// KHR_materials_volume or thickness 0, as glTF prescribes) do not refract: the transmitted
// direction is the reflected one mirrored through the surface (the roughness blurs what is
// seen through the sheet; no eta'^2 factor, the medium is the same on both sides).
// Furnace: a single-scattering GGX interface loses the energy of multiply scattered light; in
// importance units (without the eta'^2 factor) the albedo R + T is 1 for a smooth interface
// and falls with roughness (bsdf_test.cpp measures it); tessera does not compensate it.
//
// All directions are in the local shading frame (z = shading normal, on the side the ray
// arrived from). The opaque part reflects only and is two-sided (wo below the surface mirrors
// the lobes); the dielectric part transmits into the other hemisphere.

#include <glm/glm.hpp>

namespace tessera::renderer {

struct BsdfSample {
    glm::vec3 wi{0.0f};
    glm::vec3 f{0.0f};  // BSDF value (not divided by pdf, not times cos)
    float pdf = 0.0f;   // solid angle
    float eta = 1.0f;   // relative IOR crossed (1 unless refracted)
};

class Bsdf {
  public:
    Bsdf() = default;
    Bsdf(const glm::vec3& baseColor, float metallic, float roughness, float specular = 1.0f,
         const glm::vec3& specularColor = glm::vec3(1.0f), float ior = 1.5f,
         float transmission = 0.0f, bool thinWalled = true);
    // The hit is on the inside of a refracting volume (the ray arrived at the triangle's back):
    // the relative IOR across the interface becomes 1 / ior.
    void SetInside(bool inside) { eta_ = inside ? 1.0f / ior_ : ior_; }

    glm::vec3 Eval(const glm::vec3& wo, const glm::vec3& wi) const;
    float Pdf(const glm::vec3& wo, const glm::vec3& wi) const;
    // uLobe picks diffuse or specular, u the direction. False if no direction was produced.
    bool Sample(const glm::vec3& wo, float uLobe, glm::vec2 u, BsdfSample* s) const;

    // The two parts apart, for integrators that follow the dielectric interface with a path of
    // its own while another estimate covers the opaque layer (direct and igi, integrator.h):
    // SampleInterface samples tw f_dielectric alone (s->f and s->pdf are that part's), and
    // EvalOpaquePart is (1 - tw) f_opaque; Eval is their sum.
    bool SampleInterface(const glm::vec3& wo, float uLobe, glm::vec2 u, BsdfSample* s) const;
    glm::vec3 EvalOpaquePart(const glm::vec3& wo, const glm::vec3& wi) const {
        return (hasSpecular_ || hasDiffuse_) ? EvalOpaque(wo, wi) : glm::vec3(0.0f);
    }

    // Whether Sample reads uLobe: not for a single lobe (diffuse or specular alone, no
    // transmission), whose callers may skip that sampler dimension.
    bool ChoosesLobe() const { return trans_ > 0.0f || (hasDiffuse_ && hasSpecular_); }
    bool HasSpecular() const { return hasSpecular_; }
    bool HasTransmission() const { return trans_ > 0.0f; }
    bool ThinWalled() const { return thin_; }
    // The dielectric interface alone (tw = 1), exposed for tests.
    glm::vec3 EvalDielectric(const glm::vec3& wo, const glm::vec3& wi) const;
    float PdfDielectric(const glm::vec3& wo, const glm::vec3& wi) const;
    bool IsBlack() const { return black_; }
    float Alpha() const { return alpha_; }
    // Directional albedo of the dielectric specular lobe (per channel), as tabulated.
    glm::vec3 DielectricSpecularAlbedo(float cosTheta) const;

  private:
    float SpecularProbability(float cosO) const;
    glm::vec3 EvalOpaque(const glm::vec3& wo, const glm::vec3& wi) const;
    float PdfOpaque(const glm::vec3& wo, const glm::vec3& wi) const;
    bool SampleOpaque(const glm::vec3& wo, float uLobe, glm::vec2 u, glm::vec3* wi) const;
    bool SampleDielectric(const glm::vec3& wo, float uLobe, glm::vec2 u, glm::vec3* wi,
                          float* eta) const;
    // The microfacet normal of the pair (wo, wi) on the +z side, and eta' (1 for reflection
    // and thin-walled transmission). False if no microfacet connects them.
    bool DielectricHalfVector(const glm::vec3& wo, const glm::vec3& wi, glm::vec3* wm,
                              float* etap, bool* reflect) const;

    glm::vec3 diffuse_{0.0f};    // (1 - metallic) * baseColor
    glm::vec3 f0_{0.0f}, f90_{0.0f};  // mixed dielectric/metal Fresnel of the specular lobe
    glm::vec3 f0d_{0.0f}, f90d_{0.0f};  // dielectric part (for the diffuse coupling)
    glm::vec3 invOneMinusEavg_{1.0f};
    float alpha_ = 1.0f, roughness_ = 1.0f;
    float trans_ = 0.0f;             // tw: weight of the dielectric interface
    glm::vec3 tint_{1.0f};           // base colour, on transmission
    float ior_ = 1.5f, eta_ = 1.5f;  // eta_: relative IOR from the wo side (SetInside)
    bool thin_ = true;
    bool hasSpecular_ = false, hasDiffuse_ = false, black_ = true, coupled_ = false;
};

// GGX helpers, exposed for tests.
namespace ggx {
float D(const glm::vec3& h, float alpha);
float Lambda(const glm::vec3& w, float alpha);
// Visible-normal sample (Heitz 2018) for wo.z > 0.
glm::vec3 SampleVisibleNormal(const glm::vec3& wo, float alpha, glm::vec2 u);
// The same in two steps, for many samples of one wo (the albedo table): what depends on wo
// only, then a sample from r = sqrt(u.x) and phi = 2 pi u.y. Same arithmetic, same bits.
struct VisibleNormalFrame {
    glm::vec3 vh, t1, t2;  // wo in the hemisphere configuration, and two tangents
    float s;               // 0.5 (1 + vh.z)
};
VisibleNormalFrame MakeVisibleNormalFrame(const glm::vec3& wo, float alpha);
glm::vec3 SampleVisibleNormal(const VisibleNormalFrame& frame, float alpha, float r, float cosPhi,
                              float sinPhi);
// Unpolarised Fresnel reflectance of a dielectric interface for cosThetaI (negative: from
// inside) and relative IOR eta (inside over outside); 1 under total internal reflection.
float FresnelDielectric(float cosThetaI, float eta);
// Directional albedo of the specular lobe for Fresnel terms (1-(1-c)^5) and (1-c)^5:
// E(mu) = f0 * A + f90 * B. Tabulated in (mu, roughness).
glm::vec2 AlbedoTerms(float cosTheta, float roughness);
// Hemispherical averages 2 * integral mu E(mu) dmu of the two terms.
glm::vec2 AverageAlbedoTerms(float roughness);
}  // namespace ggx

}  // namespace tessera::renderer
