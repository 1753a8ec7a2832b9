// taut: plan collision-free trajectories for many robots.
//
// Exit codes (taut::Code): 0 solved; 10 no solution, 11 plan failed
// validation; 20 time limit, 21 cancelled, 22 out of memory; 30 input file
// error, 31 config error, 32 plugin error, 33 usage error, 39 internal error.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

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

// Edit distance (insertions, deletions, substitutions) of two short words.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "unknown option --confg; did you mean --config?" for the first argument
// that looks like an option the (sub)command does not have, else "".
std::string unknown_option(CLI::App& app, int argc, char** argv) {
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  CLI::App* cmd = parsed.empty() ? &app : parsed.back();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.size() < 3 || arg.rfind("--", 0) != 0) continue;
    const std::string name = arg.substr(2, arg.find('=') - std::min<std::size_t>(2, arg.find('=')));
    if (cmd->get_option_no_throw("--" + name) || app.get_option_no_throw("--" + name)) continue;
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (const CLI::Option* opt : cmd->get_options())
      for (const std::string& candidate : opt->get_lnames())
        if (const std::size_t d = edit_distance(name, candidate); d < best_distance) {
          best = candidate;
          best_distance = d;
        }
    const std::string where = cmd == &app ? "" : cmd->get_name() + ": ";
    return where + "unknown option --" + name + (best.empty() ? "" : "; did you mean --" + best + "?") +
           " (see --help)";
  }
  return {};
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
  } catch (const CLI::ExtrasError& e) {
    std::string message = taut::cli::unknown_subcommand(app, argc, argv);
    if (message.empty()) message = taut::cli::unknown_option(app, argc, argv);
    return taut::cli::report_error(static_cast<int>(taut::Code::UsageError),
                                   message.empty() ? std::string(e.what()) + " (see --help)" : message);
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
