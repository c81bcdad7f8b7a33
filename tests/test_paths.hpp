// Where the tests find the project's files (set by tests/CMakeLists.txt), and
// how they read them.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace beltc::testing {

inline std::string sourcePath(const std::string& relative) {
  return std::string(BELTC_SOURCE_DIR) + "/" + relative;
}
inline std::string buildPath(const std::string& relative) {
  return std::string(BELTC_BUILD_DIR) + "/" + relative;
}
// The beltc under test.
inline std::string beltcBinary() {
  return buildPath("tools/beltc");
}
// An empty directory `name` in the temporary directory (what was there is removed).
inline std::filesystem::path freshDirectory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
// The cells of a CSV file (no quoting: beltc writes none), row by row.
inline std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}
// Every file of a directory, by name, with its contents.
inline std::map<std::string, std::string> filesIn(const std::filesystem::path& directory) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    files[entry.path().filename().string()] = readFile(entry.path().string());
  return files;
}
// The results of a run in a directory, as filesIn gives them, without
// manifest.txt (its `run` lines hold each point's run time) and the design
// and modes (beltc run and sim write them, a program on its own does not):
// what two runs of the same drive and options must give byte for byte.
inline std::map<std::string, std::string> resultFilesIn(const std::filesystem::path& directory) {
  std::map<std::string, std::string> files = filesIn(directory);
  for (const char* name :
       {"manifest.txt", "design.json", "modes.csv", "campbell.csv", "modes.json"})
    files.erase(name);
  return files;
}
inline std::string readExample(const std::string& name) {
  return readFile(sourcePath("examples/" + name));
}
// The reference drive's text with its Sweep in steps of `step` rpm, settling
// for `settle` engine cycles (longer runs, for interruption and progress).
inline std::string referenceWithSweep(int step, int settle) {
  std::string text = readExample("reference.belt");
  text.replace(text.find("speed = 700 rpm .. 1700 rpm step 250 rpm"), 40,
               "speed = 700 rpm .. 1700 rpm step " + std::to_string(step) + " rpm");
  text.replace(text.rfind("settle = 20 cycles"), 18,
               "settle = " + std::to_string(settle) + " cycles");
  return text;
}
// The reference drive without belt mass and with its tensioner's spring and
// stops taken out: a drive with no static equilibrium.
inline std::string referenceWithoutSpring() {
  std::string text = readExample("reference.belt");
  text.replace(text.find("mass = 0.10 kg/m"), 16, "mass = 0 kg/m");
  text.replace(text.find("spring_rate = 25 N*m/rad"), 24, "spring_rate = 0 N*m/rad");
  text.replace(text.find("spring_torque = 36 N*m"), 22, "spring_torque = 0 N*m");
  text.replace(text.find("stops = [-120, -60] deg"), 23, "");
  return text;
}
// Adds flags for the generated programs the tests build (BELTC_EXTRA_CXXFLAGS),
// keeping the ones set already (a sanitizer's, say).
inline void addProgramFlags(const std::string& flags) {
  const char* before = std::getenv("BELTC_EXTRA_CXXFLAGS");
  std::string all = before ? before : "";
  if (all.find(flags) == std::string::npos) all += (all.empty() ? "" : " ") + flags;
  setenv("BELTC_EXTRA_CXXFLAGS", all.c_str(), 1);
}

}  // namespace beltc::testing
