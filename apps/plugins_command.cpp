// taut plugins: every plugin the registry finds, and the files it refused;
// with --check FILE.so, one module's descriptor and whether this taut loads it.
// Listing runs no module's code (the registry reads descriptors from the
// files); --check loads the module in a child process. Everything a module or
// a file name says is printed with control characters escaped.
#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "plugin_path_option.hpp"
#include "taut/runtime/module_check.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::cli {

namespace {

struct PluginsOptions {
  std::vector<std::string> paths;
  std::string check;
  bool check_given = false;
  std::vector<std::string> old_paths;  // --path, the old spelling
};

// `s` safe for a terminal: control characters (C0, DEL, C1) and bytes that are
// not UTF-8 as \xNN, a backslash as \\; printable UTF-8 unchanged.
std::string printable(std::string_view s) {
  std::string out;
  auto escape = [&](unsigned char c) {
    char buf[5];
    std::snprintf(buf, sizeof buf, "\\x%02x", c);
    out += buf;
  };
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\\') {
      out += "\\\\";
      ++i;
      continue;
    }
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    const std::size_t len = c >= 0xf0 && c < 0xf5 ? 4 : c >= 0xe0 && c < 0xf0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
    const auto next = ok ? static_cast<unsigned char>(s[i + 1]) : 0;
    if ((c == 0xc2 && next < 0xa0) || (c == 0xe0 && next < 0xa0) || (c == 0xf0 && next < 0x90))
      ok = false;  // C1 controls, overlong forms
    if (!ok) {
      escape(c);
      ++i;
      continue;
    }
    out.append(s.substr(i, len));
    i += len;
  }
  return out;
}

// Characters on screen (UTF-8 continuation bytes take none).
std::size_t width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

// Rows of cells, each column as wide as its widest cell, two spaces between.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], width(row[c]));
    }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - width(row[c]) + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cout << line << "\n";
  }
}

// Exit 0 if this taut would load the module, 32 (plugin error) if not.
int run_check(const std::string& file) {
  const ModuleCheck m = check_module(file);
  std::cout << "file:        " << printable(m.file) << "\n";
  if (m.descriptor_read) {
    std::cout << "abi:         " << m.abi_version << " (this taut: " << kPluginAbiVersion << ")\n";
    if (m.abi_version == kPluginAbiVersion) {
      const bool known = m.kind >= static_cast<int>(PluginKind::Graph) && m.kind <= kLastPluginKind;
      std::cout << "kind:        " << (known ? kind_name(static_cast<PluginKind>(m.kind)) : "?") << "\n"
                << "type:        " << printable(m.type) << "\n"
                << "summary:     " << printable(m.summary) << "\n"
                << "fingerprint: " << printable(m.fingerprint) << "\n";
    } else {
      std::cout << "descriptor:  laid out for ABI " << m.abi_version << ", not read further\n";
    }
  }
  std::cout << "this taut:   " << TAUT_BUILD_FINGERPRINT << "\n";
  for (const std::string& n : m.verdict.notes) std::cout << "note:        " << printable(n) << "\n";
  if (m.loadable()) {
    std::cout << "verdict:     loads\n";
    return 0;
  }
  const std::string why = printable(m.reason());
  std::cout << "verdict:     refused: " << why << "\n";
  std::cout.flush();
  std::cerr << "taut plugins: " << printable(m.file) << ": refused: " << why << "\n";
  return static_cast<int>(Code::PluginError);
}

int run_plugins(const PluginsOptions& o) {
  if (o.check_given && o.check.empty())
    return report_error(static_cast<int>(Code::UsageError), "plugins: --check needs a module file (taut_NAME.so)");
  if (o.check_given) return run_check(o.check);
  Registry registry;
  add_plugin_paths(registry, o.paths);
  add_plugin_paths(registry, o.old_paths);
  registry.scan();
  std::cout << "search path:";
  for (const auto& p : registry.search_path()) std::cout << ' ' << printable(p.string());
  std::cout << "\n";
  std::vector<std::vector<std::string>> rows = {{"kind", "type", "abi", "file", "summary"}};
  for (const PluginInfo& p : registry.plugins())
    rows.push_back({kind_name(p.kind), printable(p.type), std::to_string(p.abi_version), printable(p.file),
                    printable(p.summary)});
  print_table(rows);
  for (const BrokenPlugin& b : registry.broken())
    std::cout << "refused " << printable(b.file) << ": " << printable(b.reason) << "\n";
  std::cout << "(read from the files, no module loaded; `taut plugins --check FILE` loads one in a child process)\n";
  return 0;
}

}  // namespace

void add_plugins_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PluginsOptions>();
  CLI::App* cmd = app.add_subcommand("plugins", "List the plugins found (kind, type, ABI, file, summary) and the "
                                                "files refused, with the reason; runs no plugin's code");
  CLI::Option* check =
      cmd->add_option("--check", o->check,
                      "print one module's descriptor (kind, type, ABI, fingerprint) and whether this taut "
                      "loads it (exit 0) or refuses it, and why (exit 32); the module is loaded and one "
                      "instance made in a child process");
  add_plugin_path_option(cmd, o->paths);
  cmd->add_option("--path", o->old_paths)->group("");  // hidden alias of --plugin-path
  cmd->callback([o, check, &exit_code] {
    o->check_given = check->count() > 0;
    exit_code = run_plugins(*o);
  });
}

}  // namespace taut::cli
