#include "exr_output.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <cctype>
#include <ctime>
#include <exception>
#include <utility>

namespace tessera::imageio::internal {
namespace {

// OpenImageIO's names of the EXR compression methods.
bool CompressionByName(const std::string& name, Imf::Compression* c) {
    static const std::pair<const char*, Imf::Compression> kNames[] = {
        {"none", Imf::NO_COMPRESSION},   {"rle", Imf::RLE_COMPRESSION},
        {"zips", Imf::ZIPS_COMPRESSION}, {"zip", Imf::ZIP_COMPRESSION},
        {"piz", Imf::PIZ_COMPRESSION},   {"pxr24", Imf::PXR24_COMPRESSION},
        {"b44", Imf::B44_COMPRESSION},   {"b44a", Imf::B44A_COMPRESSION},
        {"dwaa", Imf::DWAA_COMPRESSION}, {"dwab", Imf::DWAB_COMPRESSION}};
    for (const auto& [n, value] : kNames)
        if (name == n) {
            *c = value;
            return true;
        }
    return false;
}

// Attributes OpenImageIO renames or interprets when it writes EXR (its "standard" metadata,
// its own "oiio:" and "openexr:" hints, the windows and the header's fixed fields): left to
// the module, so that a file is never written differently from before.
bool OpenImageIoInterprets(const std::string& name) {
    static const char* const kNames[] = {
        "ImageDescription", "Copyright", "Artist", "DateTime", "DocumentName", "HostComputer",
        "PixelAspectRatio", "ExposureTime", "FNumber", "worldtocamera", "worldtoscreen",
        "worldtoNDC", "smpte:TimeCode", "smpte:KeyCode", "FramesPerSecond", "chromaticities",
        "channels", "dataWindow", "displayWindow", "lineOrder", "pixelAspectRatio",
        "screenWindowCenter", "screenWindowWidth", "tiles", "type", "name", "version",
        "chunkCount", "capDate"};
    if (name.rfind("oiio:", 0) == 0 || name.rfind("openexr:", 0) == 0 ||
        name.rfind("Exif:", 0) == 0 || name.rfind("IPTC:", 0) == 0)
        return true;
    return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

// "YYYY:MM:DD HH:MM:SS", local time: the DateTime OpenImageIO adds to every file it writes.
std::string DateTimeNow() {
    std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &local);
    return buf;
}

class ExrOutput final : public ImageOutput {
  public:
    explicit ExrOutput(OutputFallback fallback) : fallback_(std::move(fallback)) {}

    bool open(const std::string& path, const OutputSpec& spec) override {
        if (!ExrWriterHandles(spec)) {
            std::string why;
            module_ = fallback_(&why);
            if (!module_) {
                error_ = why;
                return false;
            }
            return module_->open(path, spec);
        }
        path_ = path;
        spec_ = spec;
        opened_ = true;
        return true;
    }

    bool WriteImage(PixelType type, const void* pixels) override {
        if (module_) return module_->WriteImage(type, pixels);
        if (!opened_) return Fail("no file open");
        if (type != PixelType::Float) return Fail("the EXR writer takes float pixels");
        const OutputSpec& s = spec_;
        try {
            const Imath::Box2i display({0, 0}, {(s.full_width > 0 ? s.full_width : s.width) - 1,
                                                (s.full_height > 0 ? s.full_height : s.height) - 1});
            const Imath::Box2i data({s.x, s.y}, {s.x + s.width - 1, s.y + s.height - 1});
            Imf::Compression compression = Imf::ZIP_COMPRESSION;  // OpenImageIO's default
            Imf::Header header(display, data);
            header.insert("capDate", Imf::StringAttribute(DateTimeNow()));
            for (const Attribute& a : s.attributes) {
                if (a.name == "compression") {
                    CompressionByName(a.s, &compression);  // checked by ExrWriterHandles
                    continue;
                }
                switch (a.kind) {
                case Attribute::Kind::Int: header.insert(a.name, Imf::IntAttribute(a.i)); break;
                case Attribute::Kind::Float: header.insert(a.name, Imf::FloatAttribute(a.f)); break;
                case Attribute::Kind::String:
                    header.insert(a.name, Imf::StringAttribute(a.s));
                    break;
                }
            }
            header.compression() = compression;
            Imf::FrameBuffer frame;
            const size_t nc = size_t(s.nchannels), xStride = nc * sizeof(float);
            const char* base = static_cast<const char*>(pixels);
            for (size_t c = 0; c < nc; ++c) {
                header.channels().insert(s.channelnames[c], Imf::Channel(Imf::FLOAT));
                frame.insert(s.channelnames[c],
                             Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), data,
                                              xStride, xStride * size_t(s.width)));
            }
            Imf::OutputFile file(path_.c_str(), header);
            file.setFrameBuffer(frame);
            file.writePixels(s.height);
        } catch (const std::exception& e) {
            return Fail(e.what());
        }
        return true;
    }

    bool close() override {
        if (module_) return module_->close();
        opened_ = false;
        return error_.empty();
    }

    std::string geterror() override {
        if (module_) return module_->geterror();
        return std::exchange(error_, std::string());
    }

  private:
    bool Fail(const std::string& why) {
        error_ = why;
        return false;
    }

    OutputFallback fallback_;
    std::unique_ptr<ImageOutput> module_;  // the module's writer, for specs not handled here
    std::string path_, error_;
    OutputSpec spec_;
    bool opened_ = false;
};

}  // namespace

bool IsExrPath(const std::string& path) {
    const size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
    std::string ext = path.substr(dot + 1);
    for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return ext == "exr";
}

bool ExrWriterHandles(const OutputSpec& s) {
    if (s.format != PixelType::Float || s.width <= 0 || s.height <= 0 || s.nchannels <= 0 ||
        s.channelnames.size() != size_t(s.nchannels) || s.full_width < 0 || s.full_height < 0)
        return false;
    if (s.alpha_channel && *s.alpha_channel != -1) return false;  // OpenImageIO marks alpha
    for (const std::string& name : s.channelnames)
        if (name.empty()) return false;
    for (const Attribute& a : s.attributes) {
        Imf::Compression c;
        if (a.name == "compression") {
            if (a.kind != Attribute::Kind::String || !CompressionByName(a.s, &c)) return false;
        } else if (a.name.empty() || OpenImageIoInterprets(a.name)) {
            return false;
        }
    }
    return true;
}

std::unique_ptr<ImageOutput> CreateExrOutput(OutputFallback fallback) {
    return std::make_unique<ExrOutput>(std::move(fallback));
}

}  // namespace tessera::imageio::internal
