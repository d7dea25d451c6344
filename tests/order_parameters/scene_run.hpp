#pragma once
// Helpers of the order_parameters scene tests: run the tendril CLI, read a CSV by column name.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace order_scene {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out;
};

inline Result tendril(const std::string& args) {
  const std::string cmd = "'" TENDRIL_EXE "' " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int w = pclose(p);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

// Columns by name; fields after `last_numeric` (the phase and its quoted reason) are skipped.
using Table = std::vector<std::map<std::string, std::string>>;
inline Table read_csv(const fs::path& p, const std::string& stop_at = "") {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  Table t;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream ls(line);
    std::string c;
    for (std::size_t i = 0; i < head.size() && std::getline(ls, c, ','); ++i) {
      row[head[i]] = c;
      if (head[i] == stop_at) break;
    }
    t.push_back(row);
  }
  return t;
}

}  // namespace order_scene
