#include "curves_report.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.h"
#include "file_output.h"
#include "image_error.h"
#include "plot.h"

namespace tessera::tools {
namespace {

std::string Base64(const std::string& bytes) {
    static const char* table =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
        for (int k = 3; k >= 0; --k) out += table[(v >> (6 * k)) & 63];
    }
    if (i + 1 == bytes.size()) {
        uint32_t v = uint8_t(bytes[i]) << 16;
        out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += "==";
    } else if (i + 2 == bytes.size()) {
        uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8);
        out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63];
        out += "=";
    }
    return out;
}

std::string DataUri(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "";
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return "data:image/png;base64," + Base64(bytes.str());
}

std::string Html(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string Fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

double FloorOf(const Sweep& sweep) {
    std::string f = sweep.Get("noise_floor_mse");
    return f.empty() ? 0.0 : std::strtod(f.c_str(), nullptr);
}

}  // namespace

std::string CropFileName(const std::string& sampler, int spp) {
    // A sampler with options (fpo-tiled:image=data/tilesets/x.tset) names no directory.
    std::string name = sampler;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
    return name + "-" + std::to_string(spp) + ".png";
}

void WriteCurvesOutputs(const std::string& dir, const Sweep& sweep,
                        const std::vector<CurveRow>& rows) {
    namespace fs = std::filesystem;
    const fs::path d(dir);
    WriteFileAtomically((d / "sweep.txt").string(), FormatSweep(sweep));
    WriteFileAtomically((d / "curves.csv").string(), FormatCurvesCsv(rows));

    const std::vector<CurvePoint> points = Summarize(rows);
    const double floor = FloorOf(sweep);
    std::vector<std::string> samplers = SplitSamplerList(sweep.Get("samplers"));
    std::string summary =
        "sampler,spp,samples,seeds,mean_mse,sem_mse,mean_mse_minus_floor,mean_relmse,sem_relmse,"
        "mean_time_s\n";
    for (const CurvePoint& p : points) {
        char buf[320];
        std::snprintf(buf, sizeof buf, "%s,%d,%d,%d,%.9g,%.4g,%.9g,%.9g,%.4g,%.6f\n",
                      p.sampler.c_str(), p.spp, p.samples, p.seeds, p.meanMse, p.semMse,
                      p.meanMse - floor, p.meanRelmse, p.semRelmse, p.meanSeconds);
        summary += buf;
    }
    WriteFileAtomically((d / "summary.csv").string(), summary);

    // The plots: MSE with the floor subtracted (where the reference carried its variance).
    const bool haveFloor = floor > 0;
    std::vector<PlotSeries> curves, timed;
    std::vector<PlotErrorBars> bars;
    std::vector<double> slopes;
    for (const std::string& s : samplers) {
        PlotSeries c, t;
        PlotErrorBars b;
        double slope = FitSlope(points, s, floor);
        slopes.push_back(slope);
        c.label = s + (std::isfinite(slope) ? "  slope " + Fmt("%.2f", slope) : "");
        c.markers = t.markers = true;
        t.label = s;
        for (const CurvePoint& p : points) {
            if (p.sampler != s) continue;
            c.x.push_back(p.samples);
            c.y.push_back(p.meanMse - floor);
            b.low.push_back(p.meanMse - floor - p.semMse);
            b.high.push_back(p.meanMse - floor + p.semMse);
            t.x.push_back(std::max(p.meanSeconds, 1e-6));
            t.y.push_back(p.meanMse - floor);
        }
        curves.push_back(c);
        bars.push_back(b);
        timed.push_back(t);
    }
    const std::string xName = sweep.Get("x_axis").empty() ? "samples per pixel" : sweep.Get("x_axis");
    PlotOptions po;
    po.title = "mean MSE over seeds (" + sweep.Get("scene_name") + ")";
    po.xLabel = xName;
    po.yLabel = haveFloor ? "MSE - floor" : "MSE";
    po.logX = po.logY = true;
    po.height = 560;
    if (haveFloor) {
        po.yReference = floor;
        po.yReferenceLabel = "reference noise floor " + Fmt("%.3g", floor) + " (subtracted)";
    }
    WritePlot((d / "mse.png").string(), curves, po, nullptr, bars);
    PlotOptions pt = po;
    pt.title = "mean MSE against render time (" + sweep.Get("scene_name") + ")";
    pt.xLabel = "mean time of the sample loop [s]";
    WritePlot((d / "mse_time.png").string(), timed, pt);

    // report.html
    std::string h;
    h += "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>msecurve: " +
         Html(sweep.Get("scene_name")) + "</title>\n<style>body{font-family:sans-serif;margin:2em;"
         "max-width:1200px}table{border-collapse:collapse;font-size:13px}td,th{border:1px solid "
         "#ccc;padding:2px 6px;text-align:right}th{background:#eee}td.l{text-align:left}"
         "img.crop{image-rendering:pixelated;width:192px;border:1px solid #888}"
         "figure{display:inline-block;margin:4px;text-align:center;font-size:12px}</style>"
         "</head><body>\n";
    h += "<h1>MSE curves: " + Html(sweep.Get("scene_name")) + "</h1>\n";
    h += "<p>Made by <code>tessera msecurve</code>; the numbers are in curves.csv (one row per "
         "render) and summary.csv. Error bars: standard error of the mean over the seeds. ";
    if (haveFloor)
        h += "The reference's own noise (its variance channels: " +
             Html(sweep.Get("noise_floor_from")) + ") puts a floor of " + Fmt("%.4g", floor) +
             " under every MSE; the plots and the column 'MSE &minus; floor' subtract it.";
    else
        h += "The reference carries no variance: no noise floor was subtracted.";
    h += "</p>\n<img src=\"" + DataUri((d / "mse.png").string()) + "\" alt=\"MSE plot\">\n";
    h += "<img src=\"" + DataUri((d / "mse_time.png").string()) + "\" alt=\"MSE vs time\">\n";
    h += "<h2>Slopes</h2><table><tr><th>sampler</th><th>slope of log MSE over log " +
         Html(xName) + "</th></tr>\n";
    for (size_t i = 0; i < samplers.size(); ++i)
        h += "<tr><td class=l>" + Html(samplers[i]) + "</td><td>" +
             (std::isfinite(slopes[i]) ? Fmt("%.3f", slopes[i]) : std::string("n/a")) +
             "</td></tr>\n";
    h += "</table>\n<h2>Crops (first seed)</h2>\n";
    std::vector<std::string> cropSpp = SplitList(sweep.Get("report_spp"));
    const fs::path crops = d / "crops";
    for (const std::string& s : samplers) {
        h += "<div><figure><img class=crop src=\"" + DataUri((crops / "reference.png").string()) +
             "\"><figcaption>reference</figcaption></figure>";
        for (const std::string& spp : cropSpp) {
            std::string uri = DataUri((crops / CropFileName(s, std::atoi(spp.c_str()))).string());
            h += "<figure>" +
                 (uri.empty() ? std::string("<div style=\"width:192px\">(missing)</div>")
                              : "<img class=crop src=\"" + uri + "\">") +
                 "<figcaption>" + Html(s) + ", " + spp + " spp</figcaption></figure>";
        }
        h += "</div>\n";
    }
    h += "<h2>Table</h2><table><tr><th>sampler</th><th>spp</th><th>" + Html(xName) +
         "</th><th>seeds</th><th>mean MSE</th><th>&plusmn; s.e.</th><th>MSE &minus; floor</th>"
         "<th>mean relMSE</th><th>&plusmn; s.e.</th><th>time [s]</th></tr>\n";
    for (const CurvePoint& p : points)
        h += "<tr><td class=l>" + Html(p.sampler) + "</td><td>" + std::to_string(p.spp) +
             "</td><td>" + std::to_string(p.samples) + "</td><td>" + std::to_string(p.seeds) +
             "</td><td>" + Fmt("%.4e", p.meanMse) + "</td><td>" + Fmt("%.2e", p.semMse) +
             "</td><td>" + Fmt("%.4e", p.meanMse - floor) + "</td><td>" +
             Fmt("%.4e", p.meanRelmse) + "</td><td>" + Fmt("%.2e", p.semRelmse) + "</td><td>" +
             Fmt("%.4f", p.meanSeconds) + "</td></tr>\n";
    h += "</table>\n<h2>Sweep</h2><table>\n";
    for (const auto& [k, v] : sweep.fields)
        h += "<tr><td class=l>" + Html(k) + "</td><td class=l><code>" + Html(v) +
             "</code></td></tr>\n";
    h += "</table>\n</body></html>\n";
    WriteFileAtomically((d / "report.html").string(), h);
}

}  // namespace tessera::tools
