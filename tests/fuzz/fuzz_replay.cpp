// fuzz_replay <target> <file or folder>...: feeds every file (folders: every
// file inside, sorted) to the target's reader, as the fuzzer would. A file
// passes if the reader accepts it or throws taut::Error; another exception
// fails the run (exit 1, naming the file), a crash kills it. Run by CTest on
// the seed corpora and on tests/fuzz/regressions/<target>/.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_target.hpp"
#include "taut/core/status.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay <target> <file or folder>...\n");
    return 2;
  }
  const auto& all = taut::fuzz::targets();
  const auto target = std::find_if(all.begin(), all.end(), [&](const auto& t) { return std::strcmp(t.name, argv[1]) == 0; });
  if (target == all.end()) {
    std::fprintf(stderr, "fuzz_replay: no target '%s'\n", argv[1]);
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      for (const auto& e : fs::directory_iterator(argv[i]))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::is_regular_file(argv[i])) {
      files.push_back(argv[i]);
    } else {
      std::fprintf(stderr, "fuzz_replay: no file or folder '%s'\n", argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  int failed = 0, refused = 0;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "%s: ", file.c_str());
    try {
      target->run(bytes);
      std::fprintf(stderr, "accepted\n");
    } catch (const taut::Error& e) {
      ++refused;
      std::fprintf(stderr, "refused: %.200s\n", e.what());
    } catch (const std::exception& e) {
      ++failed;
      std::fprintf(stderr, "FAILED, an exception that is not taut::Error: %s\n", e.what());
    }
  }
  std::fprintf(stderr, "%s: %zu files, %d refused, %d failed\n", target->name, files.size(), refused, failed);
  return failed ? 1 : 0;
}
