#pragma once
// Image files through OpenImageIO, loaded on first use.
//
// OpenImageIO pulls in about 250 shared libraries (OpenCV, FFmpeg, GDAL, ...) whose loading
// and relocation cost ~0.3 s of CPU in every process that links it, whether it touches an
// image or not. The tessera command therefore does not link it: the OpenImageIO code lives in
// the module tessera-imageio.so, which the first call below dlopen()s, found relative to the
// executable (beside it, or in the install layout's <libdir>/tessera). Programs that link the
// target tessera::imageio_linked (tests, benchmarks) get the same code linked in instead.
//
// The types mirror the small part of OpenImageIO's ImageInput / ImageOutput / ImageBufAlgo that
// the project uses, and the module calls exactly those, so files are the same bytes as before.
// One exception: EXR files are written by OpenEXR in the loader itself (no module, no
// OpenImageIO; ~0.25 s less CPU per render), with the header OpenImageIO would write.
// Errors: functions return null / false and set *error to one line; none throw.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tessera::imageio {

// A pixel data type (of a file's channels, or of a caller's buffer).
enum class PixelType { UInt8, Half, Float, Other };

// What a file says about its image: data window (x, y, width, height) inside the display
// window (full_*), channels, and the storage type of its pixels.
struct ImageSpec {
    int x = 0, y = 0, width = 0, height = 0, depth = 1;
    int full_x = 0, full_y = 0, full_width = 0, full_height = 0;
    int nchannels = 0;
    std::vector<std::string> channelnames;
    PixelType format = PixelType::Other;
};

class ImageInput {
  public:
    virtual ~ImageInput() = default;
    virtual const ImageSpec& spec() const = 0;
    // Reads channels [0, nchannels) of the whole first subimage into `pixels` as `type`
    // (UInt8 or Float), row 0 at the top, channels interleaved.
    virtual bool ReadImage(int nchannels, PixelType type, void* pixels) = 0;
    virtual std::string geterror() = 0;
    virtual void close() = 0;
};

// An attribute of a written file's header (EXR header fields, "Software", "compression", ...).
struct Attribute {
    enum class Kind { Int, Float, String } kind = Kind::String;
    std::string name;
    int i = 0;
    float f = 0;
    std::string s;
    static Attribute Int(std::string n, int v) { return {Kind::Int, std::move(n), v, 0, {}}; }
    static Attribute Float(std::string n, float v) { return {Kind::Float, std::move(n), 0, v, {}}; }
    static Attribute String(std::string n, std::string v) {
        return {Kind::String, std::move(n), 0, 0, std::move(v)};
    }
};

// What to write: OpenImageIO's ImageSpec(width, height, nchannels, format), then the optional
// changes below, then the attributes in order.
struct OutputSpec {
    int width = 0, height = 0, nchannels = 0;
    PixelType format = PixelType::UInt8;
    // Data window origin and display window size (0: width / height); EXR only.
    int x = 0, y = 0, full_width = 0, full_height = 0;
    std::vector<std::string> channelnames;  // empty: OpenImageIO's defaults (R, G, B, A, ...)
    std::optional<int> alpha_channel;       // unset: OpenImageIO's default for nchannels
    std::vector<Attribute> attributes;
};

class ImageOutput {
  public:
    virtual ~ImageOutput() = default;
    // Opens `path` (its extension need not be the one the writer was created for).
    virtual bool open(const std::string& path, const OutputSpec& spec) = 0;
    virtual bool WriteImage(PixelType type, const void* pixels) = 0;
    virtual bool close() = 0;
    virtual std::string geterror() = 0;
};

// An 8-bit RGB picture to draw plots on (OpenImageIO's ImageBufAlgo::render_*; text with
// FreeType fonts found by name).
class Canvas {
  public:
    enum class Align { Left, Center, Right };
    struct Clip {  // half-open pixel rectangle
        int xbegin, xend, ybegin, yend;
    };
    virtual ~Canvas() = default;
    virtual void Fill(const float* rgb) = 0;
    virtual void Line(int x1, int y1, int x2, int y2, const float* rgb, bool skipFirstPoint,
                      const Clip* clip) = 0;
    virtual void Box(int x1, int y1, int x2, int y2, const float* rgb, bool fill,
                     const Clip* clip) = 0;
    virtual void Text(int x, int y, const std::string& text, int size, const std::string& font,
                      const float* rgb, Align align) = 0;
    // Writes the picture; the format follows the extension of `path`.
    virtual bool Write(const std::string& path, std::string* error) = 0;
};

// Opens an image file for reading.
std::unique_ptr<ImageInput> OpenInput(const std::string& path, std::string* error);
// Opens an image held in memory (PNG, JPEG, ... as embedded in glTF); `name` is a file name
// whose extension tells which reader to try first. Colour is read unassociated from alpha.
std::unique_ptr<ImageInput> OpenMemoryInput(const unsigned char* data, size_t size,
                                            const std::string& name, std::string* error);
// A writer for the format of `path`'s extension; null (with *error) if there is none.
std::unique_ptr<ImageOutput> CreateOutput(const std::string& path, std::string* error);
// Whether writing `path` needs the module: every format but EXR (written with OpenEXR here,
// unless a spec asks for what only OpenImageIO does, see exr_output.h).
bool NeedsModuleToWrite(const std::string& path);
// A canvas of width x height RGB pixels (draw Fill first).
std::unique_ptr<Canvas> CreateCanvas(int width, int height, std::string* error);

// Whether the module file is there, without loading it (cheap): for commands that check their
// outputs before long work. False with *error saying where it was looked for.
bool Find(std::string* error);
// Loads the module now (normally the first call above does). False with *error, which says
// where it was looked for, if it cannot be loaded.
bool Load(std::string* error);

}  // namespace tessera::imageio
