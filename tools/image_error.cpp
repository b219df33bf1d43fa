#include "image_error.h"

#include <algorithm>
#include <cmath>

#include "commands.h"
#include "tessera/imageio/image_io.h"
#include "tessera/imageio/quiet_stderr.h"

namespace tessera::tools {

std::vector<std::string> SplitList(const std::string& text) {
    std::vector<std::string> items;
    size_t start = 0;
    while (!text.empty() && start <= text.size()) {
        size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return items;
}

ErrorImage ReadErrorImage(const std::string& path, const std::vector<std::string>& wanted) {
    imageio::QuietStderr quiet;  // libpng prints its own error lines; geterror() has them too
    std::string why;
    auto in = imageio::OpenInput(path, &why);
    if (!in) {
        throw CommandError(path + ": cannot read image: " + (why.empty() ? "unknown" : why));
    }
    const imageio::ImageSpec& spec = in->spec();
    ErrorImage img;
    img.fullWidth = spec.full_width;
    img.fullHeight = spec.full_height;
    img.x0 = spec.x - spec.full_x;
    img.y0 = spec.y - spec.full_y;
    img.width = spec.width;
    img.height = spec.height;
    if (spec.depth > 1) throw CommandError(path + ": volume images are not supported");
    const int n = spec.nchannels;
    std::vector<std::string> names = spec.channelnames;
    auto find = [&](const std::string& name) {
        auto it = std::find(names.begin(), names.end(), name);
        return it == names.end() ? -1 : int(it - names.begin());
    };
    std::vector<int> index;
    if (wanted.empty()) {
        if (find("R") >= 0 && find("G") >= 0 && find("B") >= 0) {
            img.channels = {"R", "G", "B"};
        } else {
            img.channels = names;
        }
    } else {
        img.channels = wanted;
    }
    for (const std::string& c : img.channels) {
        int i = find(c);
        if (i < 0) {
            std::string have;
            for (const std::string& h : names) have += (have.empty() ? "" : ",") + h;
            throw CommandError(path + ": no channel '" + c + "' (channels: " + have + ")");
        }
        index.push_back(i);
    }
    std::vector<float> all(size_t(img.width) * img.height * n);
    if (!in->ReadImage(n, imageio::PixelType::Float, all.data()))
        throw CommandError(path + ": cannot read image: " + in->geterror());
    const size_t pixels = size_t(img.width) * img.height, k = index.size();
    img.pixels.resize(pixels * k);
    for (size_t p = 0; p < pixels; ++p)
        for (size_t c = 0; c < k; ++c) img.pixels[p * k + c] = all[p * n + index[c]];

    // The variance of the pixel means, if the file carries it.
    std::vector<int> varIndex;
    bool perChannel = true;
    for (const std::string& c : img.channels) {
        int i = find("var" + c);
        if (i < 0) perChannel = false;
        varIndex.push_back(i);
    }
    if (perChannel) {
        img.varianceSource.clear();
        for (const std::string& c : img.channels)
            img.varianceSource += (img.varianceSource.empty() ? "var" : ",var") + c;
    } else if (find("variance") >= 0 &&
               std::all_of(img.channels.begin(), img.channels.end(), [](const std::string& c) {
                   return c == "R" || c == "G" || c == "B";
               })) {
        varIndex.assign(k, find("variance"));
        img.varianceSource = "variance (luminance, for every channel)";
    } else {
        varIndex.clear();
    }
    if (!varIndex.empty()) {
        img.variance.resize(pixels * k);
        for (size_t p = 0; p < pixels; ++p)
            for (size_t c = 0; c < k; ++c) img.variance[p * k + c] = all[p * n + varIndex[c]];
    }
    return img;
}

bool CompareImages(const ErrorImage& test, const ErrorImage& ref, const ErrorOptions& options,
                   ImageErrors* result, std::string* error) {
    auto window = [](const ErrorImage& i) {
        return std::to_string(i.x0) + "," + std::to_string(i.y0) + "," +
               std::to_string(i.x0 + i.width) + "," + std::to_string(i.y0 + i.height);
    };
    if (test.fullWidth != ref.fullWidth || test.fullHeight != ref.fullHeight) {
        *error = "image size " + std::to_string(test.fullWidth) + "x" +
                 std::to_string(test.fullHeight) + " differs from the reference's " +
                 std::to_string(ref.fullWidth) + "x" + std::to_string(ref.fullHeight);
        return false;
    }
    if (test.channels != ref.channels) {
        auto join = [](const std::vector<std::string>& v) {
            std::string s;
            for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
            return s;
        };
        *error = "channels " + join(test.channels) + " differ from the reference's " +
                 join(ref.channels);
        return false;
    }
    const bool inside = test.x0 >= ref.x0 && test.y0 >= ref.y0 &&
                        test.x0 + test.width <= ref.x0 + ref.width &&
                        test.y0 + test.height <= ref.y0 + ref.height;
    const bool same = test.x0 == ref.x0 && test.y0 == ref.y0 && test.width == ref.width &&
                      test.height == ref.height;
    if (!(same || (options.testInsideReference && inside))) {
        *error = "data window " + window(test) + " differs from the reference's " + window(ref);
        return false;
    }
    ErrorWindow w = options.window;
    if (w.x1 <= w.x0 || w.y1 <= w.y0)
        w = {test.x0, test.y0, test.x0 + test.width, test.y0 + test.height};
    if (w.x0 < test.x0 || w.y0 < test.y0 || w.x1 > test.x0 + test.width ||
        w.y1 > test.y0 + test.height || w.x1 <= w.x0 || w.y1 <= w.y0) {
        *error = "window " + std::to_string(w.x0) + "," + std::to_string(w.y0) + "," +
                 std::to_string(w.x1) + "," + std::to_string(w.y1) +
                 " is not a non-empty window inside the data window " + window(test);
        return false;
    }
    const size_t k = ref.channels.size();
    const bool floor = !ref.variance.empty();
    // Kahan-free double sums: images are at most a few million values.
    double se = 0, rel = 0, seFloor = 0, relFloor = 0, peak = 1.0;
    for (int y = w.y0; y < w.y1; ++y)
        for (int x = w.x0; x < w.x1; ++x) {
            size_t ti = (size_t(y - test.y0) * test.width + (x - test.x0)) * k;
            size_t ri = (size_t(y - ref.y0) * ref.width + (x - ref.x0)) * k;
            for (size_t c = 0; c < k; ++c) {
                double r = ref.pixels[ri + c], d = double(test.pixels[ti + c]) - r;
                peak = std::max({peak, r, double(test.pixels[ti + c])});
                double denominator = r * r + options.epsilon;
                se += d * d;
                rel += d * d / denominator;
                if (floor) {
                    double v = std::max(0.0, double(ref.variance[ri + c]));
                    seFloor += v;
                    relFloor += v / denominator;
                }
            }
        }
    const double n = double(w.x1 - w.x0) * double(w.y1 - w.y0) * double(k);
    result->values = size_t(n);
    result->mse = se / n;
    result->relmse = rel / n;
    result->psnr = result->mse > 0 ? 10.0 * std::log10(peak * peak / result->mse) : INFINITY;
    result->haveFloor = floor;
    result->mseFloor = seFloor / n;
    result->relmseFloor = relFloor / n;
    return true;
}

}  // namespace tessera::tools
