// tessera texture viewer dir/ [--size XxY] [--method deterministic|stochastic|semistochastic]
//                         [--rho rho.png] [--seed S] -o viewer.html
// Writes one HTML file (the packing texture inlined as a data URI) whose WebGL2 fragment
// shader does what thesis A.1 does, per pixel: the tile of the pixel, its four corner colours
// from the colour function, the tile index i = c_nw + c_sw C + c_se C^2 + c_ne C^3, its place
// in the packing, and a textureGrad lookup into the MIP-mapped packing texture with the
// derivative scale (pixel footprint in tiling texels / packing size in texels).
//
// Differences from A.1, forced by WebGL2 (GLSL ES 3.00): no sampler1D (the packing positions
// are an integer 2D texture read with texelFetch), and 32-bit integers only: the deterministic
// colour function runs in exact integer arithmetic on (hi, lo) pairs of 32-bit words, so the
// viewer covers tilings up to the library's 64-bit bound (deterministic_coloring.h): i' of
// Eq. 2.5 from 16-bit partial products, the y term from three tables by base-3 digit groups
// (as DeterministicColoring::IndexY), and the colour as the largest c with
// i' >= ceil(c P / C) (thresholds computed exactly here), where A.1's float
// ratio would return colour C once P > 2^24. Stochastic tilings use the same permutation
// tables as tiling::StochasticColoring (passed in as a texture). Semi-stochastic tilings
// (complete or pruned sets, whose pruned packing the page holds like any packing) are
// stored: the tool makes the X x Y tiling as `texture synth` does and passes its tile
// indices as an integer texture (X, Y <= 4096).
//
// The view: URL parameters x, y (top-left of the view in tiling texels, measured from the
// tiling's top-left corner, as `tessera texture synth` images are), scale (tiling texels per
// screen pixel), method, w, h (canvas size; default the window) and bench=N (draw N frames,
// each finished with a readPixels, and write the mean frame time into <pre id="timing">).
// Mouse drag pans, the wheel zooms.
#include "texture_viewer.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "cli_parse.h"
#include "commands.h"
#include "file_output.h"
#include "tessera/textures/image.h"
#include "tessera/textures/synthesis.h"
#include "tessera/textures/tile_directory.h"
#include "tessera/tiling/deterministic_coloring.h"
#include "tessera/tiling/lattice_hash.h"
#include "tessera/tiling/stochastic_coloring.h"

namespace tessera::tools {
namespace {

struct ViewerOptions {
    std::string dir;
    std::string size;    // default 10^6 x 10^6 (semistochastic: 64 x 64)
    std::string method;  // default deterministic (pruned sets: semistochastic)
    std::string rho;     // semistochastic: the colour probability image
    uint64_t seed = 1;
    std::string output;
};

std::string Base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    for (size_t i = 0; i < in.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16;
        if (i + 1 < in.size()) v |= uint32_t(uint8_t(in[i + 1])) << 8;
        if (i + 2 < in.size()) v |= uint32_t(uint8_t(in[i + 2]));
        out += k[(v >> 18) & 63];
        out += k[(v >> 12) & 63];
        out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
        out += i + 2 < in.size() ? k[v & 63] : '=';
    }
    return out;
}

std::string ReadBytes(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw CommandError(path + ": cannot read");
    std::string s;
    char buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
    std::fclose(f);
    return s;
}

const char* kPage = R"HTML(<!doctype html>
<html><head><meta charset="utf-8"><title>tessera: corner-tiled texture</title>
<style>html,body{margin:0;height:100%;overflow:hidden;background:#000}canvas{display:block}
#hud{position:fixed;left:8px;top:8px;color:#eee;background:#0009;font:12px monospace;padding:4px 8px;white-space:pre}</style>
</head><body><canvas id="c"></canvas><div id="hud"></div><pre id="timing" style="display:none"></pre>
<script>
"use strict";
const CONFIG = @CONFIG@;
const TEXTURE = "data:image/png;base64,@TEXTURE@";
const VS = `#version 300 es
in vec2 p; void main() { gl_Position = vec4(p, 0.0, 1.0); }`;
const FS = `#version 300 es
precision highp float; precision highp int;
precision highp isampler2D; precision highp usampler2D;
uniform sampler2D tex;          // packing texture (image rows top first)
uniform isampler2D positions;   // tile index -> py * W + px (y up)
uniform usampler2D perm;        // stochastic: row 0 = P1 (1024), row 1 = P2 (1025)
uniform usampler2D ytab;        // deterministic y term l2 m2 mod p2 by base-3 digit groups
uniform isampler2D grid;        // stored tiling (semistochastic): tile index of tile (x, y)
uniform int method;             // 0 deterministic, 1 stochastic, 2 stored
uniform uint nc;
uniform ivec2 tpsize;           // packing W, H (tiles)
uniform float tileSize;
uniform uvec2 tsize;            // tiling X, Y (tiles)
uniform uint n1, n2, mask1, p2, m1, m2;
uniform uvec2 P;                // p1 p2 as (hi, lo)
uniform uvec2 thr[65];          // ceil(c P / C), c = 0..C
uniform uvec2 originTile;       // view origin: tile column, tile row from the top
uniform vec2 originPx;          // and texels inside that tile (x right, y down)
uniform float scale;            // tiling texels per screen pixel
uniform float viewH;
out vec4 color;

uvec2 add64(uvec2 a, uvec2 b) { uint lo = a.y + b.y; return uvec2(a.x + b.x + (lo < a.y ? 1u : 0u), lo); }
uvec2 sub64(uvec2 a, uvec2 b) { return uvec2(a.x - b.x - (a.y < b.y ? 1u : 0u), a.y - b.y); }
bool ge64(uvec2 a, uvec2 b) { return a.x > b.x || (a.x == b.x && a.y >= b.y); }
uvec2 mul32(uint a, uint b) {  // exact 32 x 32 -> 64 from 16-bit halves
  uint a0 = a & 0xffffu, a1 = a >> 16, b0 = b & 0xffffu, b1 = b >> 16;
  uint p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  uint mid = (p00 >> 16) + (p01 & 0xffffu) + (p10 & 0xffffu);
  return uvec2(p11 + (p01 >> 16) + (p10 >> 16) + (mid >> 16), (p00 & 0xffffu) | (mid << 16));
}
uint addmod(uint a, uint b, uint m) { return a >= m - b ? a - (m - b) : a + b; }  // a, b < m
uvec2 shl64(uint a, uint n) { return n == 0u ? uvec2(0u, a) : (n >= 32u ? uvec2(a, 0u) : uvec2(a >> (32u - n), a << n)); }
// Deterministic colour function, Eq. 2.5, exact (deterministic_coloring.h): the x term
// p2 (l1 m1 mod p1) and the y term p1 (l2 m2 mod p2), each computed once for the tile's two
// columns and two rows, then i' = (x term + y term) mod P and its colour.
uvec2 detX(uint x) {
  uint l1 = 0u;
  for (uint i = 0u; i < n1; ++i) l1 = (l1 << 1) | ((x >> i) & 1u);
  return mul32((l1 * m1) & mask1, p2);
}
uvec2 detY(uint y) {
  // l2 m2 mod p2 is additive over y's base-3 digit groups (7 digits each), as
  // DeterministicColoring::IndexY tabulates it: three lookups instead of digit and modular loops.
  uint lo = y % 2187u, rest = y / 2187u;
  uint a = texelFetch(ytab, ivec2(int(lo), 0), 0).r;
  uint b = texelFetch(ytab, ivec2(int(rest % 2187u), 1), 0).r;
  uint c = texelFetch(ytab, ivec2(int(rest / 2187u), 2), 0).r;
  return shl64(addmod(addmod(a, b, p2), c, p2), n1);
}
uint detColor(uvec2 sx, uvec2 sy) {
  uvec2 s = add64(sx, sy);
  if (ge64(s, P)) s = sub64(s, P);
  uint c = 0u;
  for (uint k = 1u; k < nc; ++k) if (ge64(s, thr[k])) c = k;
  return c;
}
uint stoColor(uint x, uint y) {
  uint h1 = texelFetch(perm, ivec2(int((texelFetch(perm, ivec2(int(x % 1024u), 0), 0).r + y % 1024u) % 1024u), 0), 0).r;
  uint h2 = texelFetch(perm, ivec2(int((texelFetch(perm, ivec2(int(x % 1025u), 1), 0).r + y % 1025u) % 1025u), 1), 0).r;
  return (h1 + h2) % nc;
}
void main() {
  // Tiling texel under the pixel centre, relative to the origin tile (x right, y down).
  vec2 rel = originPx + vec2(gl_FragCoord.x, viewH - gl_FragCoord.y) * scale;
  vec2 cell = floor(rel / tileSize);
  vec2 f = rel - cell * tileSize;             // texels inside the tile
  uint tx = (originTile.x + uint(int(cell.x))) % tsize.x;
  uint rowDown = (originTile.y + uint(int(cell.y))) % tsize.y;
  uint ty = tsize.y - 1u - rowDown;           // y up, as the colour function counts
  uint cSW, cSE, cNW, cNE;
  uint tile;
  if (method == 2) {
    tile = uint(texelFetch(grid, ivec2(int(tx), int(ty)), 0).r);
  } else {
  if (method == 0) {
    uvec2 x0 = detX(tx), x1 = detX(tx + 1u), y0 = detY(ty), y1 = detY(ty + 1u);
    cSW = detColor(x0, y0); cSE = detColor(x1, y0); cNW = detColor(x0, y1); cNE = detColor(x1, y1);
  } else {
    cSW = stoColor(tx, ty); cSE = stoColor(tx + 1u, ty); cNW = stoColor(tx, ty + 1u); cNE = stoColor(tx + 1u, ty + 1u);
  }
  tile = cNW + nc * (cSW + nc * (cSE + nc * cNE));
  }
  int pos = texelFetch(positions, ivec2(int(tile % 4096u), int(tile / 4096u)), 0).r;
  int px = pos % tpsize.x, py = pos / tpsize.x;
  vec2 size = vec2(tpsize) * tileSize;
  vec2 uv = (vec2(float(px), float(tpsize.y - 1 - py)) * tileSize + f) / size;
  color = vec4(textureGrad(tex, uv, vec2(scale / size.x, 0.0), vec2(0.0, scale / size.y)).rgb, 1.0);
}`;
const q = new URLSearchParams(location.search);
const canvas = document.getElementById("c");
const W = +(q.get("w") || innerWidth), H = +(q.get("h") || innerHeight);
canvas.width = W; canvas.height = H; canvas.style.width = W + "px"; canvas.style.height = H + "px";
const gl = canvas.getContext("webgl2", {antialias: false, preserveDrawingBuffer: true});
const hud = document.getElementById("hud");
const view = {x: +(q.get("x") || 0), y: +(q.get("y") || 0), scale: +(q.get("scale") || 1),
              method: {deterministic: 0, stochastic: 1, semistochastic: 2}[q.get("method") || CONFIG.method] || 0};
if (CONFIG.methods.indexOf(["deterministic", "stochastic", "semistochastic"][view.method]) < 0)
  view.method = ["deterministic", "stochastic", "semistochastic"].indexOf(CONFIG.methods[0]);
function compile(type, src) {
  const s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}
let prog = null;
function setup(img) {
  prog = gl.createProgram();
  gl.attachShader(prog, compile(gl.VERTEX_SHADER, VS));
  gl.attachShader(prog, compile(gl.FRAGMENT_SHADER, FS));
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(prog));
  gl.useProgram(prog);
  const buf = gl.createBuffer(); gl.bindBuffer(gl.ARRAY_BUFFER, buf);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 3, -1, -1, 3]), gl.STATIC_DRAW);
  const loc = gl.getAttribLocation(prog, "p");
  gl.enableVertexAttribArray(loc); gl.vertexAttribPointer(loc, 2, gl.FLOAT, false, 0, 0);
  // The packing texture, as stored (no colour conversion), MIP-mapped, always wrapping.
  gl.activeTexture(gl.TEXTURE0);
  const t = gl.createTexture(); gl.bindTexture(gl.TEXTURE_2D, t);
  gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, img);
  gl.generateMipmap(gl.TEXTURE_2D);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  const n = CONFIG.positions.length, pw = Math.min(n, 4096), ph = Math.ceil(n / 4096);
  const pos = new Int32Array(pw * ph).fill(-1); pos.set(CONFIG.positions);
  gl.activeTexture(gl.TEXTURE1);
  const pt = gl.createTexture(); gl.bindTexture(gl.TEXTURE_2D, pt);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32I, pw, ph, 0, gl.RED_INTEGER, gl.INT, pos);
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  const perm = new Uint32Array(1025 * 2);
  perm.set(CONFIG.perm1, 0); perm.set(CONFIG.perm2, 1025);
  gl.activeTexture(gl.TEXTURE2);
  const st = gl.createTexture(); gl.bindTexture(gl.TEXTURE_2D, st);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32UI, 1025, 2, 0, gl.RED_INTEGER, gl.UNSIGNED_INT, perm);
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  const u = (name) => gl.getUniformLocation(prog, name);
  const yt = new Uint32Array(2187 * 3); yt.set(CONFIG.det.ytab);
  gl.activeTexture(gl.TEXTURE3);
  const ytt = gl.createTexture(); gl.bindTexture(gl.TEXTURE_2D, ytt);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32UI, 2187, 3, 0, gl.RED_INTEGER, gl.UNSIGNED_INT, yt);
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  gl.uniform1i(u("tex"), 0); gl.uniform1i(u("positions"), 1); gl.uniform1i(u("perm"), 2);
  gl.uniform1i(u("ytab"), 3);
  // The stored tiling (semistochastic): X x Y tile indices, row 0 = tile row y = 0.
  const gw = CONFIG.grid.length ? CONFIG.tilesX : 1, gh = CONFIG.grid.length ? CONFIG.tilesY : 1;
  const gd = new Int32Array(gw * gh); if (CONFIG.grid.length) gd.set(CONFIG.grid);
  gl.activeTexture(gl.TEXTURE4);
  const gt = gl.createTexture(); gl.bindTexture(gl.TEXTURE_2D, gt);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32I, gw, gh, 0, gl.RED_INTEGER, gl.INT, gd);
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  gl.uniform1i(u("grid"), 4);
  gl.uniform1ui(u("nc"), CONFIG.colors);
  gl.uniform2i(u("tpsize"), CONFIG.packingW, CONFIG.packingH);
  gl.uniform1f(u("tileSize"), CONFIG.tileSize);
  gl.uniform2ui(u("tsize"), CONFIG.tilesX, CONFIG.tilesY);
  const d = CONFIG.det;
  gl.uniform1ui(u("n1"), d.n1); gl.uniform1ui(u("n2"), d.n2); gl.uniform1ui(u("mask1"), d.mask1);
  gl.uniform1ui(u("p2"), d.p2); gl.uniform1ui(u("m1"), d.m1); gl.uniform1ui(u("m2"), d.m2);
  gl.uniform2ui(u("P"), d.P[0], d.P[1]);
  const thr = new Uint32Array(65 * 2); thr.set(d.thresholds.flat());
  gl.uniform2uiv(u("thr"), thr);
}
function draw() {
  const T = CONFIG.tileSize, u = (name) => gl.getUniformLocation(prog, name);
  // Split the origin into whole tiles and texels (floats lose integers beyond 2^24).
  const cx = Math.floor(view.x / T), cy = Math.floor(view.y / T);
  const mod = (a, n) => ((a % n) + n) % n;
  gl.uniform2ui(u("originTile"), mod(cx, CONFIG.tilesX), mod(cy, CONFIG.tilesY));
  gl.uniform2f(u("originPx"), view.x - cx * T, view.y - cy * T);
  gl.uniform1f(u("scale"), view.scale);
  gl.uniform1f(u("viewH"), H);
  gl.uniform1i(u("method"), view.method);
  gl.viewport(0, 0, W, H);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  hud.textContent = `${CONFIG.tilesX} x ${CONFIG.tilesY} tiles, C = ${CONFIG.colors}, ` +
    `${["deterministic", "stochastic", "semistochastic"][view.method]}\nview x ${view.x.toFixed(1)} y ${view.y.toFixed(1)} ` +
    `scale ${view.scale.toPrecision(3)} texels/pixel (drag, wheel; m: method)`;
}
const img = new Image();
img.onload = () => {
  setup(img);
  if (q.get("hud") === "0") hud.style.display = "none";
  draw();
  const bench = +(q.get("bench") || 0);
  if (bench > 0) {
    const px = new Uint8Array(4);
    draw(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const t0 = performance.now();
    for (let i = 0; i < bench; ++i) { draw(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); }
    const ms = (performance.now() - t0) / bench;
    const el = document.getElementById("timing"); el.textContent = "frame-ms " + ms.toFixed(3); el.style.display = "block";
  }
  document.title = "ready";
};
img.src = TEXTURE;
let drag = null;
canvas.onmousedown = (e) => { drag = [e.clientX, e.clientY]; };
onmouseup = () => { drag = null; };
onmousemove = (e) => { if (!drag) return; view.x -= (e.clientX - drag[0]) * view.scale; view.y -= (e.clientY - drag[1]) * view.scale; drag = [e.clientX, e.clientY]; draw(); };
canvas.onwheel = (e) => { e.preventDefault(); const k = Math.exp(e.deltaY * 0.002);
  view.x += e.clientX * view.scale * (1 - k); view.y += e.clientY * view.scale * (1 - k); view.scale *= k; draw(); };
onkeydown = (e) => { if (e.key === "m") {  // next method the page has
  const names = ["deterministic", "stochastic", "semistochastic"];
  const k = CONFIG.methods.indexOf(names[view.method]);
  view.method = names.indexOf(CONFIG.methods[(k + 1) % CONFIG.methods.length]); draw(); } };
</script></body></html>
)HTML";

void RunViewer(const ViewerOptions& o) {
    textures::TileDirectory d;
    std::string why;
    if (!textures::ReadTileDirectory(o.dir, &d, &why)) throw CommandError(why);
    const bool pruned = d.info.set == "pruned";
    if (d.info.layout != "packing" || d.info.set == "compact")
        throw CommandError(o.dir + ": the viewer needs a complete or pruned set in a packing "
                                   "layout, this one is " + d.info.set + " (" + d.info.layout +
                                   ")");
    const std::string method = !o.method.empty() ? o.method
                                                 : (pruned ? "semistochastic" : "deterministic");
    if (method != "deterministic" && method != "stochastic" && method != "semistochastic")
        throw CommandError("--method " + method +
                           ": expected deterministic, stochastic or semistochastic");
    if (pruned && method != "semistochastic")
        throw CommandError("--method " + method + ": a pruned set takes semistochastic");
    if ((method == "semistochastic") != !o.rho.empty())
        throw CommandError("--rho: needed by, and only by, --method semistochastic");
    const std::string defaultSize = method == "semistochastic" ? "64x64" : "1000000x1000000";
    const std::string sizeText = o.size.empty() ? defaultSize : o.size;
    const auto [sx, sy] = ParseIntPair(sizeText, 'x', "--size", 1,
                                       method == "semistochastic" ? 4096 : 2147483647);
    CheckWritable(o.output, "-o");
    const int c = d.info.colors;
    tiling::DeterministicColoring h;
    if (!tiling::DeterministicColoring::Create(c, sx, sy, &h, &why))
        throw CommandError("--size " + sizeText + ": " + why);
    const tiling::StochasticColoring sto(c, o.seed);
    const tiling::Packing& p = d.info.grid;
    // Tile index -> packing position; a pruned packing's duplicates: the first copy, bottom
    // row first (as tiling::TileTextureMap).
    std::vector<int32_t> positions(size_t(tiling::CompleteTileCount(c)), -1);
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x)
            if (positions[size_t(p.At(x, y))] < 0) positions[size_t(p.At(x, y))] = y * p.width + x;
    // Semi-stochastic: the stored tiling, as `texture synth` makes it (one tile index per tile).
    std::vector<int32_t> grid;
    if (method == "semistochastic") {
        textures::Image rhoImage;
        if (!textures::ReadImageFile(o.rho, &rhoImage, &why))
            throw CommandError("--rho " + o.rho + ": " + why);
        const tiling::ColorProbabilityGrid rho = textures::RhoFromImage(rhoImage, c);
        if (!textures::MakeTileGrid(d.tileSet, textures::TilingMethod::SemiStochastic, sx, sy,
                                    o.seed, &rho, &grid, &why))
            throw CommandError("--rho " + o.rho + ": " + why);
    }
    std::vector<std::string> methods;
    if (method == "semistochastic") methods = {"semistochastic"};
    else methods = {"deterministic", "stochastic"};
    std::ostringstream cfg;
    auto list = [&](const auto& values) {
        cfg << "[";
        for (size_t i = 0; i < values.size(); ++i) cfg << (i ? "," : "") << values[i];
        cfg << "]";
    };
    const tiling::UInt128 prod = tiling::UInt128(h.p1()) * h.p2();
    cfg << "{\"colors\":" << c << ",\"tileSize\":" << d.info.tileSize << ",\"packingW\":"
        << p.width << ",\"packingH\":" << p.height << ",\"tilesX\":" << sx
        << ",\"tilesY\":" << sy << ",\"method\":\"" << method << "\",\"methods\":[";
    for (size_t k = 0; k < methods.size(); ++k) cfg << (k ? "," : "") << '"' << methods[k] << '"';
    cfg << "],\"positions\":";
    list(positions);
    cfg << ",\"grid\":";
    list(grid);
    cfg << ",\"perm1\":";
    list(sto.Table1());
    cfg << ",\"perm2\":";
    list(sto.Table2());
    const uint64_t mask1 = h.exponent1() >= 32 ? 0xffffffffULL : (uint64_t(1) << h.exponent1()) - 1;
    const uint64_t P = uint64_t(prod);
    cfg << ",\"det\":{\"n1\":" << h.exponent1() << ",\"n2\":" << h.exponent2()
        << ",\"mask1\":" << mask1 << ",\"p2\":" << h.p2() << ",\"m1\":" << (h.m1() & 0xffffffffULL)
        << ",\"m2\":" << h.m2() << ",\"P\":[" << (P >> 32) << "," << (P & 0xffffffffULL)
        << "],\"thresholds\":[";
    for (int k = 0; k <= c; ++k) {
        // ceil(k P / C), exact in 128 bits.
        const tiling::UInt128 t = (tiling::UInt128(k) * P + uint64_t(c - 1)) / uint64_t(c);
        const uint64_t t64 = k == c ? ~uint64_t(0) : uint64_t(t);
        cfg << (k ? "," : "") << "[" << (t64 >> 32) << "," << (t64 & 0xffffffffULL) << "]";
    }
    cfg << "],\"ytab\":[";
    // The y term by digit groups: group k (k = 0, 1, 2) of value v is IndexY(v 2187^k) / p1
    // (the other groups zero), valid while v 2187^k < p2; unused entries 0.
    for (int k = 0; k < 3; ++k)
        for (uint64_t v = 0; v < 2187; ++v) {
            const uint64_t y = v * (k == 0 ? 1 : (k == 1 ? 2187 : 2187 * 2187));
            const uint64_t term = y < h.p2() ? (h.IndexY(uint32_t(y)) >> h.exponent1()) : 0;
            cfg << (k || v ? "," : "") << term;
        }
    cfg << "]}}";
    std::string page = kPage;
    const std::string png = ReadBytes(d.dir + "/tiles.png");
    page.replace(page.find("@CONFIG@"), 8, cfg.str());
    page.replace(page.find("@TEXTURE@"), 9, Base64(png));
    WriteFileAtomically(o.output, page);
    std::printf("%s: WebGL2 viewer of %s, %dx%d tiles, %s (n1 = %d, n2 = %d), %zu bytes\n",
                o.output.c_str(), o.dir.c_str(), sx, sy, method.c_str(), h.exponent1(),
                h.exponent2(), page.size());
}

}  // namespace

void AddTextureViewerCommand(CLI::App& texture) {
    auto o = std::make_shared<ViewerOptions>();
    CLI::App* cmd = texture.add_subcommand(
        "viewer", "Write a self-contained WebGL2 page that pans and zooms over a corner tiling");
    cmd->add_option("dir", o->dir, "Texture tile directory (complete or pruned set)")->required();
    cmd->add_option("--size", o->size,
                    "Tiling size in tiles XxY (up to the 64-bit bound; semistochastic <= 4096)");
    cmd->add_option("--method", o->method,
                    "deterministic or stochastic (the page toggles: m), or semistochastic "
                    "(a stored tiling; pruned sets)");
    cmd->add_option("--rho", o->rho, "semistochastic: colour probability image (grey ramp)");
    cmd->add_option("--seed", o->seed, "Stochastic and semi-stochastic seed");
    cmd->add_option("-o,--output", o->output, "Output .html")->required();
    cmd->callback([o] { RunViewer(*o); });
}

}  // namespace tessera::tools
