#include "tessera/renderer/material.h"

#include "tessera/renderer/texture.h"

namespace tessera::renderer {

MaterialSet::MaterialSet(const Scene& scene) : scene_(&scene), materials_(scene.materials) {
    default_.name = "default";
    default_.metallicFactor = 0.0f;
    default_.roughnessFactor = 1.0f;
    prepared_.resize(materials_.size() + 1);
    for (int i = -1; i < static_cast<int>(materials_.size()); ++i) {
        const Material& m = Get(i);
        Prepared& p = prepared_[i + 1];
        p.textured = m.baseColorTexture.Valid() || m.metallicRoughnessTexture.Valid() ||
                     m.specularTexture.Valid() || m.specularColorTexture.Valid();
        p.normalMapped = m.normalTexture.Valid();
        p.emissiveTextured = m.emissiveTexture.Valid();
        for (const TextureRef* r : {&m.baseColorTexture, &m.metallicRoughnessTexture,
                                    &m.normalTexture, &m.specularTexture,
                                    &m.specularColorTexture})
            p.usesTexCoord1 = p.usesTexCoord1 || (r->Valid() && r->texCoord == 1);
        p.albedo = glm::vec3(m.baseColorFactor);
        p.bsdf = Bsdf(glm::vec3(m.baseColorFactor), m.metallicFactor, m.roughnessFactor,
                      m.specularFactor, m.specularColorFactor, m.ior);
        p.emission = glm::max(m.emissiveFactor * m.emissiveStrength, glm::vec3(0.0f));
    }
    textureMean_.resize(scene.textures.size(), glm::vec3(1.0f));
    for (size_t i = 0; i < scene.textures.size(); ++i) {
        const TextureImage& t = scene.textures[i];
        if (t.texels.empty()) continue;
        glm::dvec3 sum(0.0);
        for (const glm::vec4& c : t.texels) sum += glm::dvec3(c);
        textureMean_[i] = glm::vec3(sum / double(t.texels.size()));
    }
}

glm::vec2 MaterialSet::TexCoord(const Triangle& tri, const glm::vec3& b, int set) const {
    const Mesh& mesh = scene_->meshes[tri.mesh];
    // A missing TEXCOORD_1 falls back to TEXCOORD_0 (the loader warned).
    const std::vector<glm::vec2>& uv =
        set == 1 && !mesh.texCoords1.empty() ? mesh.texCoords1 : mesh.texCoords0;
    if (uv.empty()) return glm::vec2(0.0f);
    const uint32_t* idx = &mesh.indices[3 * size_t(tri.index)];
    return b.x * uv[idx[0]] + b.y * uv[idx[1]] + b.z * uv[idx[2]];
}

glm::vec4 MaterialSet::Texture(const TextureRef& ref, const glm::vec2 uv[2]) const {
    if (!ref.Valid() || ref.texture >= static_cast<int>(scene_->textures.size()))
        return glm::vec4(1.0f);
    const TextureImage& image = scene_->textures[ref.texture];
    if (image.texels.empty()) return glm::vec4(1.0f);
    glm::vec2 st = uv[ref.texCoord == 1 ? 1 : 0];
    if (!ref.transform.IsIdentity()) st = ref.transform.Apply(st);
    return SampleTexture(image, st);
}

void MaterialSet::Shade(const SurfaceHit& hit, const Triangle& tri, ShadingPoint* sp) const {
    const Material& m = Get(tri.material);
    const Prepared& prep = GetPrepared(tri.material);
    const Mesh& mesh = scene_->meshes[tri.mesh];
    const uint32_t* idx = &mesh.indices[3 * size_t(tri.index)];
    const glm::vec3& b = hit.b;
    glm::vec2 uv[2] = {glm::vec2(0.0f), glm::vec2(0.0f)};
    if (prep.textured || prep.normalMapped) {
        uv[0] = TexCoord(tri, b, 0);
        if (prep.usesTexCoord1) uv[1] = TexCoord(tri, b, 1);
    }
    sp->uv = uv[0];

    // Shading normal: interpolated vertex normals (or the geometric one), normal-mapped.
    glm::vec3 n = tri.n;
    if (!mesh.normals.empty()) {
        glm::vec3 ni = b.x * mesh.normals[idx[0]] + b.y * mesh.normals[idx[1]] +
                       b.z * mesh.normals[idx[2]];
        float len = glm::length(ni);
        if (len > 1e-12f) n = ni / len;
    }
    glm::vec3 tangent(0.0f);
    float handedness = 1.0f;
    if (!mesh.tangents.empty() && prep.normalMapped) {
        glm::vec4 ti = b.x * mesh.tangents[idx[0]] + b.y * mesh.tangents[idx[1]] +
                       b.z * mesh.tangents[idx[2]];
        tangent = glm::vec3(ti);
        handedness = mesh.tangents[idx[0]].w < 0.0f ? -1.0f : 1.0f;
    }
    if (prep.normalMapped && !mesh.tangents.empty()) {
        glm::vec3 tn = glm::vec3(Texture(m.normalTexture, uv)) * 2.0f - glm::vec3(1.0f);
        tn.x *= m.normalScale;
        tn.y *= m.normalScale;
        glm::vec3 t = tangent - n * glm::dot(n, tangent);
        float tl = glm::length(t);
        if (tl > 1e-12f) {
            t /= tl;
            glm::vec3 bt = glm::cross(n, t) * handedness;
            glm::vec3 mapped = t * tn.x + bt * tn.y + n * tn.z;
            float ml = glm::length(mapped);
            if (ml > 1e-12f) n = mapped / ml;
        }
    }
    // Two-sided shading: the frame faces the side the ray came from.
    if (glm::dot(n, hit.ng) < 0.0f) n = -n;
    sp->frame = prep.normalMapped ? Frame::FromZX(n, tangent) : Frame::FromZ(n);
    if (!prep.textured) {
        sp->albedo = prep.albedo;
        sp->bsdf = prep.bsdf;
        return;
    }

    glm::vec4 base = m.baseColorFactor;
    if (m.baseColorTexture.Valid()) base *= Texture(m.baseColorTexture, uv);
    float metallic = m.metallicFactor, roughness = m.roughnessFactor;
    if (m.metallicRoughnessTexture.Valid()) {
        glm::vec4 mr = Texture(m.metallicRoughnessTexture, uv);
        roughness *= mr.g;
        metallic *= mr.b;
    }
    float specular = m.specularFactor;
    if (m.specularTexture.Valid()) specular *= Texture(m.specularTexture, uv).a;
    glm::vec3 specularColor = m.specularColorFactor;
    if (m.specularColorTexture.Valid())
        specularColor *= glm::vec3(Texture(m.specularColorTexture, uv));
    sp->albedo = glm::vec3(base);
    sp->bsdf = Bsdf(glm::vec3(base), metallic, roughness, specular, specularColor, m.ior);
}

glm::vec3 MaterialSet::EmittedAt(const Triangle& tri, const glm::vec3& b, bool front) const {
    const Material& m = Get(tri.material);
    if (!front && !m.doubleSided) return glm::vec3(0.0f);
    const Prepared& prep = GetPrepared(tri.material);
    glm::vec3 le = prep.emission;
    if (!prep.emissiveTextured || IsBlack(le)) return le;
    glm::vec2 uv[2] = {TexCoord(tri, b, 0), glm::vec2(0.0f)};
    if (m.emissiveTexture.texCoord == 1) uv[1] = TexCoord(tri, b, 1);
    le *= glm::vec3(Texture(m.emissiveTexture, uv));
    return glm::max(le, glm::vec3(0.0f));
}

glm::vec3 MaterialSet::Emitted(const SurfaceHit& hit, const Triangle& tri) const {
    if (tri.light < 0) return glm::vec3(0.0f);
    return EmittedAt(tri, hit.b, hit.frontFace);
}

bool MaterialSet::IsEmissive(int material) const {
    const Material& m = Get(material);
    return MaxComponent(m.emissiveFactor * m.emissiveStrength) > 0.0f;
}

bool MaterialSet::IsDoubleSided(int material) const { return Get(material).doubleSided; }

glm::vec3 MaterialSet::AverageEmission(int material) const {
    const Material& m = Get(material);
    glm::vec3 le = glm::max(m.emissiveFactor * m.emissiveStrength, glm::vec3(0.0f));
    const TextureRef& ref = m.emissiveTexture;
    if (ref.Valid() && ref.texture < static_cast<int>(textureMean_.size()))
        le *= textureMean_[ref.texture];
    return le;
}

}  // namespace tessera::renderer
