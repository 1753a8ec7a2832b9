#include "path_clash.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <initializer_list>
#include <string_view>

#include "taut/core/status.hpp"
#include "taut/io/atomic_write.hpp"

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

std::string resolved(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(resolve_output_path(path), ec);
  if (ec) return fs::path(path).lexically_normal().string();
  const fs::path c = fs::weakly_canonical(p, ec);
  return (ec ? p.lexically_normal() : c).string();
}

// Writing it twice is harmless: it exists and is neither a file nor a folder.
bool is_device_or_fifo(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

std::string message(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view p : parts) out.append(p);
  return out;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  const bool ea = ::stat(a.c_str(), &sa) == 0, eb = ::stat(b.c_str(), &sb) == 0;
  if (ea && eb) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  if (ea != eb) return false;
  return resolved(a) == resolved(b);
}

void refuse_path_clashes(const std::string& command, const std::vector<NamedPath>& outputs,
                         const std::vector<NamedPath>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path))
        throw Error(Code::UsageError, message({command, ": ", out.flag, " ", out.path, " would overwrite an input, ", in.flag, " ",
                                               in.path, ": write the output elsewhere"}));
    if (is_device_or_fifo(out.path)) continue;
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (!outputs[j].path.empty() && same_file(out.path, outputs[j].path))
        throw Error(Code::UsageError, message({command, ": ", out.flag, " and ", outputs[j].flag,
                                               " name the same file ", out.path, ": give each its own"}));
  }
}

}  // namespace taut::cli
