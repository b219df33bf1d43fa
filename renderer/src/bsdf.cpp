#include "tessera/renderer/bsdf.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tessera/renderer/geometry.h"
#include "tessera/renderer/sampling.h"

namespace tessera::renderer {
namespace {

// Smallest GGX alpha: below it the lobe is numerically a mirror and D overflows.
constexpr float kMinAlpha = 1e-3f;
constexpr int kTableSize = 32;  // mu x roughness
constexpr int kTableSamplesPerAxis = 32;

float AlphaFromRoughness(float roughness) {
    return std::max(roughness * roughness, kMinAlpha);
}

// The table is uniform in s = sqrt(mu): fine steps near grazing, where E changes fastest.
float MuOfIndex(float i) {
    float s = i / (kTableSize - 1);
    return s * s;
}

float Pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}

// Directional albedo terms (A, B) and their cosine-weighted averages, computed once with a
// deterministic stratified quadrature of the visible-normal estimator F * G2 / G1.
struct AlbedoTable {
    std::array<glm::vec2, kTableSize * kTableSize> e;  // [r * N + mu]
    std::array<glm::vec2, kTableSize> avg;

    AlbedoTable() {
        constexpr int n = kTableSamplesPerAxis;
        // The quadrature's r = sqrt(u.x) and cos, sin of phi = 2 pi u.y, once per grid line
        // (the same values SampleVisibleNormal(wo, alpha, u) computes per call).
        std::array<float, n> r, cosPhi, sinPhi;
        for (int k = 0; k < n; ++k) {
            glm::vec2 u((k + 0.5f) / n, (k + 0.5f) / n);
            float phi = 2.0f * kPi * u.y;
            r[k] = std::sqrt(u.x);
            cosPhi[k] = std::cos(phi);
            sinPhi[k] = std::sin(phi);
        }
        for (int ri = 0; ri < kTableSize; ++ri) {
            float alpha = AlphaFromRoughness(float(ri) / (kTableSize - 1));
            for (int mi = 0; mi < kTableSize; ++mi) {
                float mu = std::max(MuOfIndex(float(mi)), 1e-5f);
                glm::vec3 wo(std::sqrt(std::max(0.0f, 1.0f - mu * mu)), 0.0f, mu);
                float lambdaO = ggx::Lambda(wo, alpha);
                const ggx::VisibleNormalFrame frame = ggx::MakeVisibleNormalFrame(wo, alpha);
                double a = 0.0, b = 0.0;
                for (int j = 0; j < n; ++j) {
                    for (int i = 0; i < n; ++i) {
                        glm::vec3 h = ggx::SampleVisibleNormal(frame, alpha, r[i], cosPhi[j],
                                                               sinPhi[j]);
                        float c = glm::dot(wo, h);
                        glm::vec3 wi = 2.0f * c * h - wo;
                        if (wi.z <= 0.0f || c <= 0.0f) continue;
                        float w = (1.0f + lambdaO) / (1.0f + lambdaO + ggx::Lambda(wi, alpha));
                        float f5 = Pow5(1.0f - c);
                        a += w * (1.0f - f5);
                        b += w * f5;
                    }
                }
                e[ri * kTableSize + mi] = glm::vec2(float(a / (n * n)), float(b / (n * n)));
            }
            // 2 * integral of mu E(mu) dmu over the interpolant (linear in s = sqrt(mu)):
            // with mu = s^2 the integrand 4 s^3 E(s) is a quintic per segment, which 3-point
            // Gauss-Legendre integrates exactly, so the diffuse coupling integrates to exactly
            // 1 - E(mu_o).
            glm::dvec2 sum(0.0);
            const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
            const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
            for (int mi = 0; mi + 1 < kTableSize; ++mi) {
                double s0 = double(mi) / (kTableSize - 1), s1 = double(mi + 1) / (kTableSize - 1);
                glm::dvec2 e0 = e[ri * kTableSize + mi], e1 = e[ri * kTableSize + mi + 1];
                for (int k = 0; k < 3; ++k) {
                    double t = 0.5 * (gx[k] + 1.0);
                    double sv = s0 + t * (s1 - s0);
                    sum += gw[k] * 0.5 * (s1 - s0) * 4.0 * sv * sv * sv * ((1.0 - t) * e0 + t * e1);
                }
            }
            avg[ri] = glm::vec2(sum);
        }
    }
};

const AlbedoTable& Table() {
    static const AlbedoTable table;
    return table;
}

}  // namespace

namespace ggx {

float D(const glm::vec3& h, float alpha) {
    float a2 = alpha * alpha;
    float t = h.z * h.z * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * t * t);
}

float Lambda(const glm::vec3& w, float alpha) {
    float cos2 = w.z * w.z;
    float sin2 = std::max(0.0f, 1.0f - cos2);
    if (cos2 <= 0.0f) return 1e30f;
    float tan2 = sin2 / cos2;
    return 0.5f * (std::sqrt(1.0f + alpha * alpha * tan2) - 1.0f);
}

VisibleNormalFrame MakeVisibleNormalFrame(const glm::vec3& wo, float alpha) {
    VisibleNormalFrame f;
    f.vh = glm::normalize(glm::vec3(alpha * wo.x, alpha * wo.y, wo.z));
    float lensq = f.vh.x * f.vh.x + f.vh.y * f.vh.y;
    f.t1 = lensq > 0.0f ? glm::vec3(-f.vh.y, f.vh.x, 0.0f) / std::sqrt(lensq)
                        : glm::vec3(1.0f, 0.0f, 0.0f);
    f.t2 = glm::cross(f.vh, f.t1);
    f.s = 0.5f * (1.0f + f.vh.z);
    return f;
}

glm::vec3 SampleVisibleNormal(const VisibleNormalFrame& f, float alpha, float r, float cosPhi,
                              float sinPhi) {
    float p1 = r * cosPhi;
    float p2 = r * sinPhi;
    p2 = (1.0f - f.s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + f.s * p2;
    glm::vec3 nh = p1 * f.t1 + p2 * f.t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * f.vh;
    return glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(1e-6f, nh.z)));
}

glm::vec3 SampleVisibleNormal(const glm::vec3& wo, float alpha, glm::vec2 u) {
    float phi = 2.0f * kPi * u.y;
    return SampleVisibleNormal(MakeVisibleNormalFrame(wo, alpha), alpha, std::sqrt(u.x),
                               std::cos(phi), std::sin(phi));
}

float FresnelDielectric(float cosThetaI, float eta) {
    cosThetaI = std::clamp(cosThetaI, -1.0f, 1.0f);
    if (cosThetaI < 0.0f) {
        eta = 1.0f / eta;
        cosThetaI = -cosThetaI;
    }
    float sin2T = (1.0f - cosThetaI * cosThetaI) / (eta * eta);
    if (sin2T >= 1.0f) return 1.0f;
    float cosT = std::sqrt(std::max(0.0f, 1.0f - sin2T));
    float rParallel = (eta * cosThetaI - cosT) / (eta * cosThetaI + cosT);
    float rPerpendicular = (cosThetaI - eta * cosT) / (cosThetaI + eta * cosT);
    return 0.5f * (rParallel * rParallel + rPerpendicular * rPerpendicular);
}

glm::vec2 AlbedoTerms(float cosTheta, float roughness) {
    const AlbedoTable& t = Table();
    float x = std::sqrt(std::clamp(cosTheta, 0.0f, 1.0f)) * (kTableSize - 1);
    float y = std::clamp(roughness, 0.0f, 1.0f) * (kTableSize - 1);
    int x0 = std::min(static_cast<int>(x), kTableSize - 2);
    int y0 = std::min(static_cast<int>(y), kTableSize - 2);
    float fx = x - x0, fy = y - y0;
    const glm::vec2* row0 = &t.e[y0 * kTableSize];
    const glm::vec2* row1 = &t.e[(y0 + 1) * kTableSize];
    glm::vec2 a = row0[x0] * (1.0f - fx) + row0[x0 + 1] * fx;
    glm::vec2 b = row1[x0] * (1.0f - fx) + row1[x0 + 1] * fx;
    return a * (1.0f - fy) + b * fy;
}

glm::vec2 AverageAlbedoTerms(float roughness) {
    const AlbedoTable& t = Table();
    float y = std::clamp(roughness, 0.0f, 1.0f) * (kTableSize - 1);
    int y0 = std::min(static_cast<int>(y), kTableSize - 2);
    float fy = y - y0;
    return t.avg[y0] * (1.0f - fy) + t.avg[y0 + 1] * fy;
}

}  // namespace ggx

Bsdf::Bsdf(const glm::vec3& baseColor, float metallic, float roughness, float specular,
           const glm::vec3& specularColor, float ior, float transmission, bool thinWalled) {
    glm::vec3 base = glm::clamp(baseColor, 0.0f, 1.0f);
    float m = std::clamp(std::isfinite(metallic) ? metallic : 0.0f, 0.0f, 1.0f);
    roughness_ = std::clamp(std::isfinite(roughness) ? roughness : 1.0f, 0.0f, 1.0f);
    alpha_ = AlphaFromRoughness(roughness_);
    float spec = std::clamp(std::isfinite(specular) ? specular : 1.0f, 0.0f, 1.0f);
    float eta = std::isfinite(ior) && ior >= 1.0f ? ior : 1.5f;
    float t = std::clamp(std::isfinite(transmission) ? transmission : 0.0f, 0.0f, 1.0f);
    // Transmission through an interface of ior 1 is no interface at all: nothing to refract.
    trans_ = (1.0f - m) * t;
    tint_ = base;
    ior_ = eta_ = eta;
    thin_ = thinWalled;
    // The opaque part: weight 1 - tw, with the metal share renormalised (see bsdf.h).
    const float opaque = 1.0f - trans_;
    const float mo = opaque > 0.0f ? std::min(1.0f, m / opaque) : 0.0f;
    float r0 = (eta - 1.0f) / (eta + 1.0f);
    f0d_ = glm::min(r0 * r0 * glm::max(specularColor, glm::vec3(0.0f)), glm::vec3(1.0f)) * spec;
    // Schlick's f90 fades out with f0 below ior 1.5 (r0^2 = 0.04), so that ior 1 (no
    // interface) reflects nothing at any angle, as KHR_materials_ior intends.
    f90d_ = glm::vec3(spec * std::min(1.0f, 25.0f * r0 * r0));
    f0_ = glm::mix(f0d_, base, mo) * opaque;
    f90_ = glm::mix(f90d_, glm::vec3(1.0f), mo) * opaque;
    diffuse_ = (1.0f - mo) * base * opaque;
    hasSpecular_ = MaxComponent(glm::max(f0_, f90_)) > 0.0f;
    hasDiffuse_ = MaxComponent(diffuse_) > 0.0f;
    coupled_ = hasDiffuse_ && MaxComponent(glm::max(f0d_, f90d_)) > 0.0f;
    if (coupled_) {
        glm::vec2 avg = ggx::AverageAlbedoTerms(roughness_);
        glm::vec3 eAvg = f0d_ * avg.x + f90d_ * avg.y;
        invOneMinusEavg_ = 1.0f / glm::max(glm::vec3(1.0f) - eAvg, glm::vec3(1e-4f));
    }
    black_ = !hasSpecular_ && !hasDiffuse_ && !(trans_ > 0.0f);
}

glm::vec3 Bsdf::DielectricSpecularAlbedo(float cosTheta) const {
    glm::vec2 t = ggx::AlbedoTerms(cosTheta, roughness_);
    return f0d_ * t.x + f90d_ * t.y;
}

float Bsdf::SpecularProbability(float cosO) const {
    if (!hasDiffuse_) return 1.0f;
    if (!hasSpecular_) return 0.0f;
    glm::vec2 t = ggx::AlbedoTerms(cosO, roughness_);
    float es = Luminance(f0_ * t.x + f90_ * t.y);
    glm::vec3 d = diffuse_;
    if (coupled_) d *= glm::vec3(1.0f) - (f0d_ * t.x + f90d_ * t.y);
    float ed = Luminance(d);
    float p = es / std::max(es + ed, 1e-12f);
    return std::clamp(p, 0.1f, 0.9f);
}

glm::vec3 Bsdf::EvalOpaque(const glm::vec3& woIn, const glm::vec3& wiIn) const {
    glm::vec3 wo = woIn, wi = wiIn;
    if (wo.z < 0.0f) {
        wo.z = -wo.z;
        wi.z = -wi.z;
    }
    if (wo.z <= 0.0f || wi.z <= 0.0f) return glm::vec3(0.0f);
    glm::vec3 f(0.0f);
    if (hasDiffuse_) {
        glm::vec3 k = diffuse_ * kInvPi;
        if (coupled_) {
            glm::vec2 to = ggx::AlbedoTerms(wo.z, roughness_);
            glm::vec2 ti = ggx::AlbedoTerms(wi.z, roughness_);
            k *= (glm::vec3(1.0f) - (f0d_ * to.x + f90d_ * to.y)) *
                 (glm::vec3(1.0f) - (f0d_ * ti.x + f90d_ * ti.y)) * invOneMinusEavg_;
        }
        f += k;
    }
    if (hasSpecular_) {
        glm::vec3 h = wo + wi;
        float len = glm::length(h);
        if (len > 0.0f) {
            h /= len;
            float c = std::max(0.0f, glm::dot(wo, h));
            float g2 = 1.0f / (1.0f + ggx::Lambda(wo, alpha_) + ggx::Lambda(wi, alpha_));
            glm::vec3 fr = f0_ + (f90_ - f0_) * Pow5(1.0f - c);
            f += fr * (ggx::D(h, alpha_) * g2 / (4.0f * wo.z * wi.z));
        }
    }
    return f;
}

float Bsdf::PdfOpaque(const glm::vec3& woIn, const glm::vec3& wiIn) const {
    glm::vec3 wo = woIn, wi = wiIn;
    if (wo.z < 0.0f) {
        wo.z = -wo.z;
        wi.z = -wi.z;
    }
    if (wo.z <= 0.0f || wi.z <= 0.0f || !(hasSpecular_ || hasDiffuse_)) return 0.0f;
    float pSpec = SpecularProbability(wo.z);
    float pdf = (1.0f - pSpec) * CosineHemispherePdf(wi.z);
    if (pSpec > 0.0f) {
        glm::vec3 h = wo + wi;
        float len = glm::length(h);
        if (len > 0.0f) {
            h /= len;
            float g1 = 1.0f / (1.0f + ggx::Lambda(wo, alpha_));
            pdf += pSpec * g1 * ggx::D(h, alpha_) / (4.0f * wo.z);
        }
    }
    return pdf;
}

bool Bsdf::SampleOpaque(const glm::vec3& woIn, float uLobe, glm::vec2 u, glm::vec3* wiOut) const {
    if (!(hasSpecular_ || hasDiffuse_) || woIn.z == 0.0f) return false;
    bool flip = woIn.z < 0.0f;
    glm::vec3 wo = woIn;
    if (flip) wo.z = -wo.z;
    float pSpec = SpecularProbability(wo.z);
    glm::vec3 wi;
    if (uLobe < pSpec) {
        glm::vec3 h = ggx::SampleVisibleNormal(wo, alpha_, u);
        wi = 2.0f * glm::dot(wo, h) * h - wo;
        if (wi.z <= 0.0f) return false;
    } else {
        wi = SampleCosineHemisphere(u);
        if (wi.z <= 0.0f) return false;
    }
    if (flip) wi.z = -wi.z;
    *wiOut = wi;
    return true;
}

// ---- the dielectric interface ------------------------------------------------------------

bool Bsdf::DielectricHalfVector(const glm::vec3& wo, const glm::vec3& wi, glm::vec3* wm,
                                float* etap, bool* reflect) const {
    if (wo.z == 0.0f || wi.z == 0.0f) return false;
    *reflect = wo.z * wi.z > 0.0f;
    *etap = 1.0f;
    glm::vec3 h;
    if (*reflect) {
        h = wo + wi;
    } else if (thin_) {
        h = wo + glm::vec3(wi.x, wi.y, -wi.z);  // the mirrored reflection
    } else {
        *etap = wo.z > 0.0f ? eta_ : 1.0f / eta_;
        h = wi * *etap + wo;
    }
    float len2 = glm::dot(h, h);
    if (!(len2 > 0.0f)) return false;
    h /= std::sqrt(len2);
    if (h.z < 0.0f) h = -h;
    // Microfacets seen from the back by either direction do not connect them.
    glm::vec3 wiSide = (!*reflect && thin_) ? glm::vec3(wi.x, wi.y, -wi.z) : wi;
    if (glm::dot(h, wiSide) * wiSide.z < 0.0f || glm::dot(h, wo) * wo.z < 0.0f) return false;
    *wm = h;
    return true;
}

glm::vec3 Bsdf::EvalDielectric(const glm::vec3& wo, const glm::vec3& wi) const {
    glm::vec3 wm;
    float etap;
    bool reflect;
    if (!DielectricHalfVector(wo, wi, &wm, &etap, &reflect)) return glm::vec3(0.0f);
    // Thin-walled: the sheet's front-face Fresnel on either side.
    // eta_ is the far side's IOR over the near (+z) side's, wm faces +z: a negative cosine
    // (wo below, from shading normals) is light leaving the far side.
    float F = thin_ ? ggx::FresnelDielectric(std::abs(glm::dot(wo, wm)), ior_)
                    : ggx::FresnelDielectric(glm::dot(wo, wm), eta_);
    float g2 = 1.0f / (1.0f + ggx::Lambda(wo, alpha_) + ggx::Lambda(wi, alpha_));
    float d = ggx::D(wm, alpha_);
    float cosO = std::abs(wo.z), cosI = std::abs(wi.z);
    if (reflect) return glm::vec3(F * d * g2 / (4.0f * cosO * cosI));
    if (thin_) return tint_ * ((1.0f - F) * d * g2 / (4.0f * cosO * cosI));
    float wiM = glm::dot(wi, wm), woM = glm::dot(wo, wm);
    float denom = wiM + woM / etap;
    float ft = (1.0f - F) * d * g2 * std::abs(wiM * woM / (cosI * cosO * denom * denom));
    return tint_ * (ft / (etap * etap));
}

float Bsdf::PdfDielectric(const glm::vec3& wo, const glm::vec3& wi) const {
    glm::vec3 wm;
    float etap;
    bool reflect;
    if (!DielectricHalfVector(wo, wi, &wm, &etap, &reflect)) return 0.0f;
    float woM = glm::dot(wo, wm);
    float F = thin_ ? ggx::FresnelDielectric(std::abs(woM), ior_)
                    : ggx::FresnelDielectric(woM, eta_);
    // Visible-normal density of wm seen from wo (SampleDielectric mirrors wo and the sampled
    // normal through z when wo is below, which keeps |wo.wm|).
    float g1 = 1.0f / (1.0f + ggx::Lambda(wo, alpha_));
    float pm = g1 * std::abs(woM) * ggx::D(wm, alpha_) / std::abs(wo.z);
    if (reflect || thin_) return pm / (4.0f * std::abs(woM)) * (reflect ? F : 1.0f - F);
    float wiM = glm::dot(wi, wm);
    float denom = wiM + woM / etap;
    return pm * std::abs(wiM) / (denom * denom) * (1.0f - F);
}

bool Bsdf::SampleDielectric(const glm::vec3& wo, float uLobe, glm::vec2 u, glm::vec3* wi,
                            float* eta) const {
    if (wo.z == 0.0f) return false;
    const float side = wo.z > 0.0f ? 1.0f : -1.0f;
    glm::vec3 woUp(wo.x, wo.y, std::abs(wo.z));
    glm::vec3 h = ggx::SampleVisibleNormal(woUp, alpha_, u);
    h.z *= side;  // the microfacet normal on wo's side
    float c = glm::dot(wo, h);
    if (c <= 0.0f) return false;
    float etaFromWo = side > 0.0f ? eta_ : 1.0f / eta_;  // inside over wo's side
    float F = thin_ ? ggx::FresnelDielectric(c, ior_) : ggx::FresnelDielectric(c, etaFromWo);
    *eta = 1.0f;
    if (uLobe < F) {
        *wi = 2.0f * c * h - wo;
        return wi->z * wo.z > 0.0f;
    }
    if (thin_) {
        glm::vec3 r = 2.0f * c * h - wo;
        *wi = glm::vec3(r.x, r.y, -r.z);
        return wi->z * wo.z < 0.0f;
    }
    // Refraction through h (Snell's law in vector form).
    float sin2T = std::max(0.0f, 1.0f - c * c) / (etaFromWo * etaFromWo);
    if (sin2T >= 1.0f) return false;  // (F is 1 then: not reached)
    float cosT = std::sqrt(1.0f - sin2T);
    *wi = -wo / etaFromWo + (c / etaFromWo - cosT) * h;
    *eta = etaFromWo;
    return wi->z * wo.z < 0.0f;
}

// ---- the whole BSDF ------------------------------------------------------------------------

glm::vec3 Bsdf::Eval(const glm::vec3& wo, const glm::vec3& wi) const {
    glm::vec3 f = (hasSpecular_ || hasDiffuse_) ? EvalOpaque(wo, wi) : glm::vec3(0.0f);
    if (trans_ > 0.0f) f += trans_ * EvalDielectric(wo, wi);
    return f;
}

float Bsdf::Pdf(const glm::vec3& wo, const glm::vec3& wi) const {
    if (black_) return 0.0f;
    const float pT = trans_;
    float pdf = pT < 1.0f ? (1.0f - pT) * PdfOpaque(wo, wi) : 0.0f;
    if (pT > 0.0f) pdf += pT * PdfDielectric(wo, wi);
    return pdf;
}

bool Bsdf::Sample(const glm::vec3& wo, float uLobe, glm::vec2 u, BsdfSample* s) const {
    if (black_ || wo.z == 0.0f) return false;
    // The dielectric interface with probability tw; uLobe is rescaled for the choice within.
    const float pT = trans_;
    glm::vec3 wi;
    float eta = 1.0f;
    if (uLobe < pT) {
        if (!SampleDielectric(wo, std::min(uLobe / pT, 0.99999994f), u, &wi, &eta)) return false;
    } else {
        float v = pT > 0.0f ? std::min((uLobe - pT) / (1.0f - pT), 0.99999994f) : uLobe;
        if (!SampleOpaque(wo, v, u, &wi)) return false;
    }
    s->wi = wi;
    s->pdf = Pdf(wo, wi);
    if (!(s->pdf > 0.0f)) return false;
    s->f = Eval(wo, wi);
    s->eta = eta;
    return true;
}

bool Bsdf::SampleInterface(const glm::vec3& wo, float uLobe, glm::vec2 u, BsdfSample* s) const {
    if (!(trans_ > 0.0f) || wo.z == 0.0f) return false;
    glm::vec3 wi;
    float eta = 1.0f;
    if (!SampleDielectric(wo, std::min(uLobe, 0.99999994f), u, &wi, &eta)) return false;
    s->wi = wi;
    s->pdf = PdfDielectric(wo, wi);
    if (!(s->pdf > 0.0f)) return false;
    s->f = trans_ * EvalDielectric(wo, wi);
    s->eta = eta;
    return true;
}

}  // namespace tessera::renderer
