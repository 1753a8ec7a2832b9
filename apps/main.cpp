// taut: plan collision-free trajectories for many robots.
//
// Exit codes (taut::Code): 0 solved; 10 no solution, 11 plan failed
// validation; 20 time limit, 21 cancelled, 22 out of memory; 30 input file
// error, 31 config error, 32 plugin error, 33 usage error, 39 internal error.
#include <iostream>
#include <string>

#include "commands.hpp"
#include "taut/core/status.hpp"
#include "taut/version.hpp"

namespace taut::cli {

int report_error(int code, const std::string& message) {
  std::cerr << "taut: " << message << '\n';
  return code;
}

namespace {

// "unknown subcommand 'x'" when the first word names no subcommand, else "".
std::string unknown_subcommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  std::string names;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->check_name(argv[1])) return {};
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return "unknown subcommand '" + std::string(argv[1]) + "' (subcommands: " + names + "; see --help)";
}

}  // namespace

}  // namespace taut::cli

int main(int argc, char** argv) {
  CLI::App app{"taut " TAUT_VERSION
               ": collision-free any-angle trajectories for many robots (PiBT-8, string pulling, SIPP)"};
  app.set_version_flag("--version", TAUT_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  taut::cli::add_plan_command(app, exit_code);
  taut::cli::add_validate_command(app, exit_code);
  taut::cli::add_plugins_command(app, exit_code);
  taut::cli::add_slice_command(app, exit_code);
  taut::cli::add_render_command(app, exit_code);
  taut::cli::add_run_command(app, exit_code);
  taut::cli::add_bench_command(app, exit_code);
  taut::cli::add_report_command(app, exit_code);
  app.footer(
      "Exit codes: 0 solved; 10 no solution, 11 invalid plan; 20 time limit, 21 cancelled, 22 out of "
      "memory; 30 input, 31 config, 32 plugin, 33 usage, 39 internal error.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string unknown = taut::cli::unknown_subcommand(app, argc, argv);
    return taut::cli::report_error(static_cast<int>(taut::Code::UsageError),
                                   unknown.empty() ? std::string(e.what()) + " (see --help)" : unknown);
  } catch (const taut::Error& e) {
    return taut::cli::report_error(static_cast<int>(e.code()), e.what());
  } catch (const std::bad_alloc&) {
    return taut::cli::report_error(static_cast<int>(taut::Code::OutOfMemory), "out of memory");
  } catch (const std::exception& e) {
    return taut::cli::report_error(static_cast<int>(taut::Code::InternalError), e.what());
  }
  return exit_code;
}
