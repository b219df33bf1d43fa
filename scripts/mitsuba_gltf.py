"""Mitsuba 3 plugins for the glTF features Mitsuba has no built-in plugin for.

    import mitsuba as mi
    mi.set_variant("llvm_ad_rgb")
    import mitsuba_gltf
    mitsuba_gltf.register()       # before mi.load_file() of a scene from mitsuba_export.py

gltf_thin_dielectric  glTF's thin-walled transmission (KHR_materials_transmission without
    KHR_materials_volume), as tessera renders it (renderer/src/bsdf.cpp): one GGX interface
    of the sheet's IOR, height-correlated Smith masking-shadowing, exact dielectric Fresnel of
    a single interface; reflection F D G2 / (4 |cos_i cos_o|), and transmission along the
    reflected direction mirrored through the surface, tint (1 - F) D G2 / (4 |cos_i cos_o|)
    (no refraction, no eta^2: the same medium on both sides). Two-sided. Sampled by visible
    normals, then reflection with probability F. Parameters: alpha (GGX), eta (IOR), tint (rgb).
    Mitsuba's own `thindielectric` is a smooth sheet whose reflectance sums the slab's inner
    reflections (2R / (1 + R)); it is not the same material.

The file is a second implementation of the formula (Dr.Jit), not a copy of tessera's code.
"""

import drjit as dr
import mitsuba as mi


def _lambda(w, alpha):
    """Smith's Lambda for GGX (isotropic)."""
    cos2 = dr.square(mi.Frame3f.cos_theta(w))
    tan2 = dr.maximum(1.0 - cos2, 0.0) / dr.maximum(cos2, 1e-30)
    return 0.5 * (dr.sqrt(1.0 + alpha * alpha * tan2) - 1.0)


class GltfThinDielectric(mi.BSDF):
    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        self.alpha = mi.Float(props.get("alpha", 0.1))
        self.eta = mi.Float(props.get("eta", 1.5))
        tint = props.get("tint", mi.ScalarColor3f(1.0))
        self.tint = mi.Color3f(tint) if not isinstance(tint, mi.Texture) else None
        if self.tint is None:
            raise RuntimeError("gltf_thin_dielectric: tint must be an rgb value")
        both = mi.BSDFFlags.FrontSide | mi.BSDFFlags.BackSide
        reflection = mi.BSDFFlags.GlossyReflection | both
        transmission = mi.BSDFFlags.GlossyTransmission | both
        self.m_components = [reflection, transmission]
        self.m_flags = reflection | transmission

    # wi (Mitsuba: towards the viewer) and wo in the local frame; both made to face +z.
    def _terms(self, wi, wo):
        side = dr.sign(mi.Frame3f.cos_theta(wi))
        wi_up = mi.Vector3f(wi.x, wi.y, wi.z * side)
        wo_up = mi.Vector3f(wo.x, wo.y, wo.z * side)
        reflect = wo_up.z > 0.0
        wo_mirror = mi.Vector3f(wo_up.x, wo_up.y, dr.abs(wo_up.z))
        m = dr.normalize(wi_up + wo_mirror)
        distr = mi.MicrofacetDistribution(mi.MicrofacetType.GGX, self.alpha, True)
        c = dr.dot(wi_up, m)
        F = mi.fresnel(dr.abs(c), self.eta)[0]
        D = distr.eval(m)
        g2 = 1.0 / (1.0 + _lambda(wi_up, self.alpha) + _lambda(wo_mirror, self.alpha))
        cos_i, cos_o = dr.abs(wi_up.z), dr.abs(wo_up.z)
        valid = (cos_i > 0.0) & (cos_o > 0.0) & (c > 0.0) & (dr.dot(wo_mirror, m) > 0.0)
        base = D * g2 / (4.0 * cos_i * cos_o)
        value = dr.select(reflect, mi.Color3f(F * base), self.tint * ((1.0 - F) * base))
        # Visible-normal density of m, times the Jacobian of the (mirrored) reflection.
        pdf_m = distr.pdf(wi_up, m)
        pdf = pdf_m / (4.0 * dr.abs(c)) * dr.select(reflect, F, 1.0 - F)
        return value, pdf, valid

    def sample(self, ctx, si, sample1, sample2, active):
        wi = si.wi
        side = dr.sign(mi.Frame3f.cos_theta(wi))
        wi_up = mi.Vector3f(wi.x, wi.y, wi.z * side)
        distr = mi.MicrofacetDistribution(mi.MicrofacetType.GGX, self.alpha, True)
        m, _ = distr.sample(wi_up, sample2)
        c = dr.dot(wi_up, m)
        F = mi.fresnel(dr.abs(c), self.eta)[0]
        reflect = sample1 < F
        r = mi.reflect(wi_up, m)
        wo_up = mi.Vector3f(r.x, r.y, dr.select(reflect, r.z, -r.z))
        wo = mi.Vector3f(wo_up.x, wo_up.y, wo_up.z * side)
        value, pdf, valid = self._terms(wi, wo)
        bs = dr.zeros(mi.BSDFSample3f)
        bs.wo = wo
        bs.pdf = pdf
        bs.eta = 1.0
        bs.sampled_type = mi.UInt32(dr.select(reflect, mi.UInt32(+mi.BSDFFlags.GlossyReflection),
                                              mi.UInt32(+mi.BSDFFlags.GlossyTransmission)))
        bs.sampled_component = dr.select(reflect, mi.UInt32(0), mi.UInt32(1))
        ok = active & valid & (c > 0.0) & (r.z > 0.0) & (pdf > 0.0)
        weight = value * dr.abs(mi.Frame3f.cos_theta(wo)) / dr.maximum(pdf, 1e-30)
        return bs, dr.select(ok, weight, 0.0)

    def eval(self, ctx, si, wo, active):
        value, _, valid = self._terms(si.wi, wo)
        return dr.select(active & valid, value * dr.abs(mi.Frame3f.cos_theta(wo)), 0.0)

    def pdf(self, ctx, si, wo, active):
        _, pdf, valid = self._terms(si.wi, wo)
        return dr.select(active & valid, pdf, 0.0)

    def eval_pdf(self, ctx, si, wo, active):
        value, pdf, valid = self._terms(si.wi, wo)
        ok = active & valid
        return (dr.select(ok, value * dr.abs(mi.Frame3f.cos_theta(wo)), 0.0),
                dr.select(ok, pdf, 0.0))

    def to_string(self):
        return f"GltfThinDielectric[alpha={self.alpha}, eta={self.eta}, tint={self.tint}]"


def register():
    mi.register_bsdf("gltf_thin_dielectric", lambda props: GltfThinDielectric(props))
