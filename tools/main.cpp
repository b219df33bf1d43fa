// tessera: corner-tile samplers, point sets and a compact path tracer.
//
// The error contract (docs/errors.md) is kept here, for every command at once: a parse error
// of CLI11, a CommandError, a failed allocation or an internal error each end as one escaped,
// bounded line "tessera: ..." on stderr and exit status 1 (2 for internal errors); numeric
// options are checked for their type's range and for finiteness before any command runs;
// temporary output files are removed on SIGINT/SIGTERM.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <new>

#include "film_point_cache.h"
#include "cli_parse.h"
#include "commands.h"
#include "file_output.h"
#include "limits.h"
#include "messages.h"

int main(int argc, char** argv) {
    CLI::App app{"tessera: corner-tile samplers, point sets and a compact path tracer"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "tessera 0.1.0");
    // Show defaults in every --help.
    app.option_defaults()->always_capture_default();
    // Options of the root (--max-memory) may follow the subcommand.
    app.fallthrough();

    using namespace tessera::tools;
    AddMemoryLimitOption(app);
    InstallFilmPointSetProvider("");  // --sampler fpo/ccvt: film-wide sets built and cached
#ifdef TESSERA_HAVE_RENDER_COMMAND
    AddRenderCommand(app);
#endif
#ifdef TESSERA_HAVE_ZONEPLATE_COMMAND
    AddZonePlateCommand(app);
#endif
    AddTilingCommands(app);
#ifdef TESSERA_HAVE_TEXTURE_COMMAND
    AddTextureCommands(app);
#endif
#ifdef TESSERA_HAVE_POINTS_COMMAND
    AddPointsCommands(app);
#endif
#ifdef TESSERA_HAVE_TILESET_COMMAND
    AddTilesetCommands(app);
#endif
    AddSamplersCommands(app);
    AddMseCommand(app);
#ifdef TESSERA_HAVE_MSECURVE_COMMAND
    AddMseCurveCommand(app);
#endif
    // After every command is registered, so that new commands get the checks too.
    CheckNumericOptions(app);
    InstallTempFileCleanup();

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        PrintError(DescribeParseError(app, e));
        return 1;
    } catch (const CommandError& e) {
        PrintError(e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        PrintError("out of memory (see --max-memory in docs/errors.md)");
        return 1;
    } catch (const std::exception& e) {
        PrintError(std::string("internal error: ") + e.what());
        return 2;
    }
    return 0;
}
