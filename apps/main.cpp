// taut: plan collision-free trajectories for many robots.
//
// Exit codes (taut::Code): 0 solved; 10 no solution, 11 plan failed
// validation; 20 time limit, 21 cancelled, 22 out of memory; 30 input file
// error, 31 config error, 32 plugin error, 33 usage error, 39 internal error.
#include <iostream>

#include "commands.hpp"
#include "taut/core/status.hpp"
#include "taut/version.hpp"

namespace taut::cli {

int report_error(int code, const std::string& message) {
  std::cerr << "taut: " << message << '\n';
  return code;
}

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
    return taut::cli::report_error(static_cast<int>(taut::Code::UsageError),
                                   std::string(e.what()) + " (see --help)");
  } catch (const taut::Error& e) {
    return taut::cli::report_error(static_cast<int>(e.code()), e.what());
  } catch (const std::bad_alloc&) {
    return taut::cli::report_error(static_cast<int>(taut::Code::OutOfMemory), "out of memory");
  } catch (const std::exception& e) {
    return taut::cli::report_error(static_cast<int>(taut::Code::InternalError), e.what());
  }
  return exit_code;
}
