#pragma once
// The taut command line: one file per subcommand. Each add_*_command adds its
// subcommand to `app` and sets `exit_code` when it runs (a taut::Code value).
#include <CLI/CLI.hpp>

namespace taut::cli {

void add_plan_command(CLI::App& app, int& exit_code);
void add_validate_command(CLI::App& app, int& exit_code);
void add_plugins_command(CLI::App& app, int& exit_code);
void add_slice_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);

// Prints "taut: <message>" on stderr and returns the code as an int.
int report_error(int code, const std::string& message);

}  // namespace taut::cli
