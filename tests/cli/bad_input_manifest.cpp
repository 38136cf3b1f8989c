#include "bad_input_manifest.h"

#include <set>
#include <sstream>
#include <stdexcept>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  const auto end = text.find_last_not_of(" \t\r");
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

// "gen a b ; gen2 c" → the steps, each a generator and its words.
std::vector<SetupStep> setupSteps(const std::string& text) {
  std::vector<SetupStep> steps;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const auto end = std::min(text.find(';', begin), text.size());
    auto parts = words(text.substr(begin, end - begin));
    if (!parts.empty()) steps.push_back({parts.front(), {parts.begin() + 1, parts.end()}});
    begin = end + 1;
  }
  return steps;
}

}  // namespace

std::vector<CorpusCase> readManifest(const std::filesystem::path& path) {
  std::vector<CorpusCase> cases;
  std::set<std::string> names;
  int lineNumber = 0;
  for (const auto& line : readLines(path)) {
    ++lineNumber;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    // Fields are separated by '|': name, arguments, expected text and the optional setup.
    std::vector<std::string> fields;
    std::size_t begin = 0;
    for (int i = 0; i < 3; ++i) {
      const auto bar = line.find('|', begin);
      if (bar == std::string::npos) break;
      fields.push_back(line.substr(begin, bar - begin));
      begin = bar + 1;
    }
    fields.push_back(line.substr(begin));
    if (fields.size() < 3)
      throw std::runtime_error(path.string() + ":" + std::to_string(lineNumber) + ": bad manifest line: " + line);
    CorpusCase c{trim(fields[0]), words(fields[1]), trim(fields[2]), {}};
    if (fields.size() == 4) c.setup = setupSteps(fields[3]);
    if (c.name.empty() || c.expected.empty() || !names.insert(c.name).second)
      throw std::runtime_error(path.string() + ":" + std::to_string(lineNumber) +
                               ": a case needs a new name and an expected text: " + line);
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace dojo::cli_test
