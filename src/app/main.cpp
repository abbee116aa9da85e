// flypath: camera flythroughs along spline paths. This file only wires the subcommands and
// turns errors into messages and exit statuses: 0 success, 2 bad input (with file:line:col),
// 1 a failure of the environment (unwritable folder, full disk) or an internal error.

#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/diagnostics_output.h"
#include "app/signals.h"
#include "core/error.h"

#ifndef FLYPATH_VERSION
#define FLYPATH_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{"flypath " FLYPATH_VERSION
               ": turn a camera path authored in YAML into a rendered flythrough.\n"
               "Run 'flypath <command> --help' for a command's options.",
               "flypath"};
  app.set_version_flag("--version", FLYPATH_VERSION);
  app.require_subcommand(1, 1);
  app.fallthrough(false);
  flypath::app::registerSampleCommand(app);
  flypath::app::registerCheckCommand(app);
  flypath::app::registerTessellateCommand(app);
  flypath::app::registerRenderCommand(app);
  flypath::app::registerPlotCommand(app);
  flypath::app::registerPreviewCommand(app);
  flypath::app::registerExportCommand(app);
  flypath::app::registerAssetCommands(app);
  // A first word that is neither an option nor a command is a mistyped command.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string commands;
    for (const CLI::App* command : app.get_subcommands({})) {
      known = known || command->get_name() == argv[1];
      commands += (commands.empty() ? "" : ", ") + command->get_name();
    }
    if (!known) {
      std::fprintf(
          stderr,
          "flypath: error: unknown command '%s'; the commands are %s (see flypath --help)\n",
          argv[1], commands.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version exit 0; usage errors are bad input.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const flypath::app::Interrupted& e) {
    // SIGINT / SIGTERM: the summary of what was finished, and the shell's 128 + signal.
    std::fprintf(stderr, "flypath: %s\n", e.what());
    return e.exitStatus();
  } catch (const flypath::IoError& e) {
    flypath::app::printError(e);
    return 1;
  } catch (const flypath::Error& e) {
    flypath::app::printError(e);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flypath: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
