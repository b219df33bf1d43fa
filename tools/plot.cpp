#include "plot.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "tessera/imageio/image_io.h"

#include "commands.h"
#include "file_output.h"

namespace tessera::tools {

namespace {

constexpr int kLeft = 80, kRight = 24, kTop = 44, kBottom = 56;
constexpr const char* kFont = "DejaVuSans";

const float kPalette[][3] = {{0.12f, 0.47f, 0.71f}, {0.84f, 0.15f, 0.16f}, {0.17f, 0.63f, 0.17f},
                             {1.00f, 0.50f, 0.05f}, {0.58f, 0.40f, 0.74f}, {0.55f, 0.34f, 0.29f},
                             {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f}};

// About five "nice" tick values (1, 2, 5 x 10^k steps) covering [lo, hi].
std::vector<double> NiceTicks(double lo, double hi) {
    double span = hi - lo;
    if (!(span > 0)) return {lo};
    double raw = span / 5.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag * (raw / mag < 1.5 ? 1 : raw / mag < 3.5 ? 2 : raw / mag < 7.5 ? 5 : 10);
    std::vector<double> ticks;
    for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step)
        ticks.push_back(std::abs(t) < 1e-12 * span ? 0.0 : t);
    return ticks;
}

// On a log axis spanning a decade or more: 1, 2, 5 x 10^k below three decades, else whole
// decades (not 3.162 = 10^0.5).
std::vector<double> AxisTicks(double lo, double hi, bool logAxis) {
    if (!logAxis || hi - lo < 1.0) return NiceTicks(lo, hi);
    std::vector<double> ticks;
    const bool fine = hi - lo < 3.0;
    double step = fine ? 1.0 : std::max(1.0, std::ceil((hi - lo) / 8.0));
    for (double d = std::floor(lo / step) * step; d <= hi + 1e-9; d += step)
        for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
            double t = d + std::log10(m);
            if (t >= lo - 1e-9 && t <= hi + 1e-9) ticks.push_back(t);
        }
    return ticks;
}

std::string TickLabel(double v, bool logAxis) {
    char buf[32];
    if (logAxis) v = std::pow(10.0, v);
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

struct Range {
    double lo = INFINITY, hi = -INFINITY;
    void Extend(double v) {
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
};

}  // namespace

void WritePlot(const std::string& path, const std::vector<PlotSeries>& series,
               const PlotOptions& opt, OutputFiles* batch,
               const std::vector<PlotErrorBars>& errorBars) {
    auto tx = [&](double v) { return opt.logX ? (v > 0 ? std::log10(v) : NAN) : v; };
    auto ty = [&](double v) { return opt.logY ? (v > 0 ? std::log10(v) : NAN) : v; };
    Range xr, yr;
    for (const PlotSeries& s : series)
        for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            if (std::isfinite(tx(s.x[i])) && std::isfinite(ty(s.y[i])))
                xr.Extend(tx(s.x[i])), yr.Extend(ty(s.y[i]));
        }
    if (std::isfinite(opt.yReference)) yr.Extend(ty(opt.yReference));
    if (!std::isnan(opt.xMin)) xr.lo = tx(opt.xMin);
    if (!std::isnan(opt.xMax)) xr.hi = tx(opt.xMax);
    if (!std::isnan(opt.yMin)) yr.lo = ty(opt.yMin);
    if (!std::isnan(opt.yMax)) yr.hi = ty(opt.yMax);
    if (!(xr.lo < xr.hi)) xr = {xr.lo - 1, xr.lo + 1};
    if (!(yr.lo < yr.hi)) yr = {yr.lo - 1, yr.lo + 1};
    if (!std::isfinite(xr.lo) || !std::isfinite(yr.lo)) xr = {0, 1}, yr = {0, 1};
    if (std::isnan(opt.yMin) && std::isnan(opt.yMax)) {  // a little air above and below
        double pad = 0.04 * (yr.hi - yr.lo);
        yr.lo -= pad, yr.hi += pad;
    }

    const int W = opt.width, H = opt.height;
    const int x0 = kLeft, x1 = W - kRight, y0 = kTop, y1 = H - kBottom;
    auto px = [&](double v) { return int(std::lround(x0 + (v - xr.lo) / (xr.hi - xr.lo) * (x1 - x0))); };
    auto py = [&](double v) { return int(std::lround(y1 - (v - yr.lo) / (yr.hi - yr.lo) * (y1 - y0))); };

    std::string why;
    std::unique_ptr<imageio::Canvas> canvas = imageio::CreateCanvas(W, H, &why);
    if (!canvas) throw CommandError(path + ": cannot write plot: " + why);
    imageio::Canvas& img = *canvas;
    using Align = imageio::Canvas::Align;
    const float white[3] = {1, 1, 1}, black[3] = {0, 0, 0}, grid[3] = {0.88f, 0.88f, 0.88f};
    img.Fill(white);

    const imageio::Canvas::Clip plotArea{x0, x1 + 1, y0, y1 + 1};
    for (double t : AxisTicks(xr.lo, xr.hi, opt.logX)) {
        int x = px(t);
        img.Line(x, y0, x, y1, grid, false, nullptr);
        img.Line(x, y1, x, y1 + 5, black, false, nullptr);
        img.Text(x, y1 + 22, TickLabel(t, opt.logX), 13, kFont, black, Align::Center);
    }
    for (double t : AxisTicks(yr.lo, yr.hi, opt.logY)) {
        int y = py(t);
        img.Line(x0, y, x1, y, grid, false, nullptr);
        img.Line(x0 - 5, y, x0, y, black, false, nullptr);
        img.Text(x0 - 8, y + 5, TickLabel(t, opt.logY), 13, kFont, black, Align::Right);
    }
    if (std::isfinite(opt.yReference) && std::isfinite(ty(opt.yReference))) {
        int y = py(ty(opt.yReference));
        const float ref[3] = {0.4f, 0.4f, 0.4f};
        for (int x = x0; x < x1; x += 8)
            img.Line(x, y, std::min(x + 4, x1), y, ref, false, nullptr);
        if (!opt.yReferenceLabel.empty())
            img.Text(x0 + 6, y - 4, opt.yReferenceLabel, 12, kFont, ref, Align::Left);
    }
    img.Box(x0, y0, x1, y1, black, false, nullptr);

    for (size_t k = 0; k < series.size(); ++k) {
        const PlotSeries& s = series[k];
        const float* c = kPalette[k % 8];
        bool havePrev = false;
        int prevX = 0, prevY = 0;
        for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            double vx = tx(s.x[i]), vy = ty(s.y[i]);
            if (!std::isfinite(vx) || !std::isfinite(vy)) {
                havePrev = false;
                continue;
            }
            int x = std::clamp(px(vx), x0, x1), y = std::clamp(py(vy), y0, y1);
            if (havePrev) {  // two pixels wide
                img.Line(prevX, prevY, x, y, c, true, &plotArea);
                img.Line(prevX, prevY + 1, x, y + 1, c, true, &plotArea);
            }
            if (s.markers) img.Box(x - 2, y - 2, x + 2, y + 2, c, true, &plotArea);
            if (k < errorBars.size() && i < errorBars[k].low.size() &&
                i < errorBars[k].high.size()) {
                // Bars may reach below a log axis's range (mean - error <= 0): clip at the edge.
                double lo = ty(errorBars[k].low[i]), hi = ty(errorBars[k].high[i]);
                int ya = std::isfinite(lo) ? std::clamp(py(lo), y0, y1) : y1;
                int yb = std::isfinite(hi) ? std::clamp(py(hi), y0, y1) : y;
                img.Line(x, ya, x, yb, c, true, &plotArea);
                img.Line(x - 3, ya, x + 3, ya, c, true, &plotArea);
                img.Line(x - 3, yb, x + 3, yb, c, true, &plotArea);
            }
            prevX = x, prevY = y, havePrev = true;
        }
        // Legend, top right inside the plot area.
        if (!s.label.empty()) {
            int ly = y0 + 18 + int(k) * 18;
            img.Line(x1 - 230, ly - 5, x1 - 205, ly - 5, c, false, nullptr);
            img.Box(x1 - 230, ly - 6, x1 - 205, ly - 4, c, true, nullptr);
            img.Text(x1 - 198, ly, s.label, 13, kFont, black, Align::Left);
        }
    }
    img.Text(W / 2, 28, opt.title, 17, kFont, black, Align::Center);
    img.Text((x0 + x1) / 2, H - 12, opt.xLabel, 14, kFont, black, Align::Center);
    img.Text(8, y0 - 14, opt.yLabel, 14, kFont, black, Align::Left);

    OutputFiles single;
    OutputFiles& files = batch ? *batch : single;
    if (!img.Write(files.Stage(path), &why)) {
        throw CommandError(path + ": cannot write plot: " + (why.empty() ? "write failed" : why));
    }
    if (!batch) single.Commit();
}

}  // namespace tessera::tools
