#pragma once
// Runs the ocmb executable from the source folder (paths in messages are relative).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "test_paths.hpp"

namespace ocmb::test {

struct RunResult {
  int code = -1;
  std::string out, err;
};

inline std::string TempPath(const std::string& name) {
  return std::string(kTestTmp) + "/" + name;
}

inline std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// `ocmb ARGS` run by the shell in the source folder; ARGS may hold redirections.
inline RunResult Run(const std::string& args) {
  static int counter = 0;
  const std::string err = TempPath("stderr." + std::to_string(getpid()) + "." + std::to_string(counter++));
  const std::string command = "cd '" + std::string(kSourceDir) + "' && '" + kExe + "' " + args + " 2>'" + err + "'";
  RunResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.err = Slurp(err);
  std::remove(err.c_str());
  return r;
}

}  // namespace ocmb::test
