// The OpenImageIO side of tessera::imageio (module.h): every call the project makes into
// OpenImageIO, made exactly as the callers made them before the module existed.
#include <algorithm>
#include <exception>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "module.h"

namespace tessera::imageio {
namespace {

namespace IBA = OIIO::ImageBufAlgo;

OIIO::TypeDesc ToOiio(PixelType type) {
    switch (type) {
        case PixelType::UInt8: return OIIO::TypeDesc::UINT8;
        case PixelType::Half: return OIIO::TypeDesc::HALF;
        case PixelType::Float: return OIIO::TypeDesc::FLOAT;
        case PixelType::Other: break;
    }
    return OIIO::TypeDesc::UNKNOWN;
}

PixelType FromOiio(OIIO::TypeDesc type) {
    if (type == OIIO::TypeDesc::UINT8) return PixelType::UInt8;
    if (type == OIIO::TypeDesc::HALF) return PixelType::Half;
    if (type == OIIO::TypeDesc::FLOAT) return PixelType::Float;
    return PixelType::Other;
}

std::string What(const std::exception& e) { return std::string("OpenImageIO: ") + e.what(); }

class OiioInput final : public ImageInput {
  public:
    // `reader` (memory input) must outlive the input; owned here.
    OiioInput(std::unique_ptr<OIIO::ImageInput> in,
              std::unique_ptr<OIIO::Filesystem::IOMemReader> reader = nullptr)
        : reader_(std::move(reader)), in_(std::move(in)) {
        const OIIO::ImageSpec& s = in_->spec();
        spec_.x = s.x, spec_.y = s.y, spec_.width = s.width, spec_.height = s.height;
        spec_.depth = s.depth;
        spec_.full_x = s.full_x, spec_.full_y = s.full_y;
        spec_.full_width = s.full_width, spec_.full_height = s.full_height;
        spec_.nchannels = s.nchannels;
        spec_.channelnames = s.channelnames;
        spec_.format = FromOiio(s.format);
    }
    const ImageSpec& spec() const override { return spec_; }
    bool ReadImage(int nchannels, PixelType type, void* pixels) override {
        try {
            return in_->read_image(0, 0, 0, nchannels, ToOiio(type), pixels);
        } catch (const std::exception& e) {
            error_ = What(e);
            return false;
        }
    }
    std::string geterror() override {
        std::string why = error_.empty() ? in_->geterror() : error_;
        error_.clear();
        return why;
    }
    void close() override { in_->close(); }

  private:
    std::unique_ptr<OIIO::Filesystem::IOMemReader> reader_;  // destroyed after in_
    std::unique_ptr<OIIO::ImageInput> in_;
    ImageSpec spec_;
    std::string error_;
};

std::unique_ptr<ImageInput> OpenInput(const std::string& path, std::string* error) {
    try {
        auto in = OIIO::ImageInput::open(path);
        if (!in) {
            *error = OIIO::geterror();
            return nullptr;
        }
        return std::make_unique<OiioInput>(std::move(in));
    } catch (const std::exception& e) {
        *error = What(e);
        return nullptr;
    }
}

std::unique_ptr<ImageInput> OpenMemoryInput(const unsigned char* data, size_t size,
                                            const std::string& name, std::string* error) {
    try {
        auto reader = std::make_unique<OIIO::Filesystem::IOMemReader>(data, size);
        // glTF colour and alpha are independent (unassociated): no premultiplication on read.
        // OIIO 2.4's readers take the proxy from the configuration (the ioproxy argument of
        // open() alone makes them look for a file on disk).
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        void* proxy = reader.get();
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        auto in = OIIO::ImageInput::open(name, &config, reader.get());
        if (!in) {
            *error = OIIO::geterror();
            return nullptr;
        }
        return std::make_unique<OiioInput>(std::move(in), std::move(reader));
    } catch (const std::exception& e) {
        *error = What(e);
        return nullptr;
    }
}

class OiioOutput final : public ImageOutput {
  public:
    explicit OiioOutput(std::unique_ptr<OIIO::ImageOutput> out) : out_(std::move(out)) {}
    bool open(const std::string& path, const OutputSpec& o) override {
        try {
            OIIO::ImageSpec spec(o.width, o.height, o.nchannels, ToOiio(o.format));
            spec.x = o.x;
            spec.y = o.y;
            spec.full_x = 0;
            spec.full_y = 0;
            spec.full_width = o.full_width > 0 ? o.full_width : o.width;
            spec.full_height = o.full_height > 0 ? o.full_height : o.height;
            if (!o.channelnames.empty()) spec.channelnames = o.channelnames;
            if (o.alpha_channel) spec.alpha_channel = *o.alpha_channel;
            for (const Attribute& a : o.attributes) {
                switch (a.kind) {
                    case Attribute::Kind::Int: spec.attribute(a.name, a.i); break;
                    case Attribute::Kind::Float: spec.attribute(a.name, a.f); break;
                    case Attribute::Kind::String: spec.attribute(a.name, a.s); break;
                }
            }
            return out_->open(path, spec);
        } catch (const std::exception& e) {
            error_ = What(e);
            return false;
        }
    }
    bool WriteImage(PixelType type, const void* pixels) override {
        try {
            return out_->write_image(ToOiio(type), pixels);
        } catch (const std::exception& e) {
            error_ = What(e);
            return false;
        }
    }
    bool close() override { return out_->close(); }
    std::string geterror() override {
        std::string why = error_.empty() ? out_->geterror() : error_;
        error_.clear();
        return why;
    }

  private:
    std::unique_ptr<OIIO::ImageOutput> out_;
    std::string error_;
};

std::unique_ptr<ImageOutput> CreateOutput(const std::string& path, std::string* error) {
    try {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) {
            *error = OIIO::geterror();
            return nullptr;
        }
        return std::make_unique<OiioOutput>(std::move(out));
    } catch (const std::exception& e) {
        *error = What(e);
        return nullptr;
    }
}

class OiioCanvas final : public Canvas {
  public:
    OiioCanvas(int width, int height)
        : img_(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8)) {}
    void Fill(const float* rgb) override { IBA::fill(img_, Colour(rgb)); }
    void Line(int x1, int y1, int x2, int y2, const float* rgb, bool skipFirstPoint,
              const Clip* clip) override {
        IBA::render_line(img_, x1, y1, x2, y2, Colour(rgb), skipFirstPoint, Roi(clip));
    }
    void Box(int x1, int y1, int x2, int y2, const float* rgb, bool fill,
             const Clip* clip) override {
        IBA::render_box(img_, x1, y1, x2, y2, Colour(rgb), fill, Roi(clip));
    }
    void Text(int x, int y, const std::string& text, int size, const std::string& font,
              const float* rgb, Align align) override {
        IBA::TextAlignX ax = align == Align::Center ? IBA::TextAlignX::Center
                             : align == Align::Right ? IBA::TextAlignX::Right
                                                     : IBA::TextAlignX::Left;
        IBA::render_text(img_, x, y, text, size, font, Colour(rgb), ax);
    }
    bool Write(const std::string& path, std::string* error) override {
        try {
            if (img_.write(path)) return true;
            *error = img_.geterror();
        } catch (const std::exception& e) {
            *error = What(e);
        }
        return false;
    }

  private:
    static OIIO::cspan<float> Colour(const float* rgb) { return OIIO::cspan<float>(rgb, 3); }
    static OIIO::ROI Roi(const Clip* clip) {
        return clip ? OIIO::ROI(clip->xbegin, clip->xend, clip->ybegin, clip->yend)
                    : OIIO::ROI::All();
    }
    OIIO::ImageBuf img_;
};

std::unique_ptr<Canvas> CreateCanvas(int width, int height, std::string* error) {
    try {
        return std::make_unique<OiioCanvas>(width, height);
    } catch (const std::exception& e) {
        *error = What(e);
        return nullptr;
    }
}

const internal::Module kModule = {internal::kAbi, TESSERA_VERSION, OpenInput, OpenMemoryInput,
                                  CreateOutput, CreateCanvas};

#ifdef TESSERA_IMAGEIO_LINKED
const bool kRegistered = internal::RegisterLinkedModule(&kModule);
#endif

}  // namespace
}  // namespace tessera::imageio

extern "C" __attribute__((visibility("default")))
const tessera::imageio::internal::Module* tessera_imageio_module_v1() {
    return &tessera::imageio::kModule;
}
