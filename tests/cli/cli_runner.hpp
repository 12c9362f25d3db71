// Running the keypose binary as a user would, for the command-line tests.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace keypose::test {

struct CliRun {
  int exit_code = -1;  ///< -1 when the process did not exit normally.
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `keypose ARGS` (KEYPOSE_BINARY) in `working_dir` through the shell, with `environment`
/// ("NAME=value ...") in front; standard output and error pass through files in `scratch`.
inline CliRun run_keypose(const std::filesystem::path& working_dir, const std::filesystem::path& scratch,
                          const std::string& args, const std::string& environment = {}) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command = "cd '" + working_dir.string() + "' && " + environment + " '" + KEYPOSE_BINARY + "' " +
                              args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace keypose::test
