#pragma once

// The subcommands of `flypath`. Each registers its options on the CLI and runs as the CLI's
// callback; errors leave as flypath::Error for main() to print.

#include <CLI/CLI.hpp>

namespace flypath::app {

void registerSampleCommand(CLI::App& app);
void registerCheckCommand(CLI::App& app);
void registerTessellateCommand(CLI::App& app);
void registerRenderCommand(CLI::App& app);
void registerPlotCommand(CLI::App& app);
void registerPreviewCommand(CLI::App& app);
void registerExportCommand(CLI::App& app);
// `flypath sky` and `flypath texture` (asset_commands.cpp).
void registerAssetCommands(CLI::App& app);

}  // namespace flypath::app
