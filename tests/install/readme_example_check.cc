// readme_example_check EXPECTED ACTUAL: exit 0 when every field of EXPECTED is in ACTUAL with the
// same value, else 1 with the first difference on stderr. Each file holds one JSON document or
// NDJSON (one document per line; then line i is checked against line i, and the counts must
// agree). Objects are compared by the keys EXPECTED shows (a README answer is shortened); arrays
// element by element, with the same length; numbers, strings, booleans and null exactly, but for
// elapsed_ms, which only has to be there.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

using Json = nlohmann::json;

std::vector<Json> ReadDocuments(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  Json whole = Json::parse(text.str(), nullptr, false);
  if (!whole.is_discarded()) return {whole};
  std::vector<Json> out;
  std::istringstream lines(text.str());
  std::string line;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    Json doc = Json::parse(line, nullptr, false);
    if (doc.is_discarded()) throw std::runtime_error(path + ": not JSON or NDJSON: " + line.substr(0, 80));
    out.push_back(std::move(doc));
  }
  return out;
}

// The first place where `actual` does not show `expected`, or "" when it does.
std::string Difference(const Json& expected, const Json& actual, const std::string& where) {
  if (expected.is_object()) {
    if (!actual.is_object()) return where + ": not an object";
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key)) return where + "/" + key + ": missing";
      if (key == "elapsed_ms") continue;  // a time, different in every run: present is enough
      std::string d = Difference(value, actual.at(key), where + "/" + key);
      if (!d.empty()) return d;
    }
    return "";
  }
  if (expected.is_array()) {
    if (!actual.is_array() || actual.size() != expected.size()) {
      return where + ": expected " + expected.dump() + ", got " + actual.dump().substr(0, 200);
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      std::string d = Difference(expected[i], actual[i], where + "/" + std::to_string(i));
      if (!d.empty()) return d;
    }
    return "";
  }
  const bool same = expected.is_number() && actual.is_number() ? expected.get<double>() == actual.get<double>()
                                                               : expected == actual;
  return same ? "" : where + ": expected " + expected.dump() + ", got " + actual.dump().substr(0, 200);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: readme_example_check EXPECTED ACTUAL\n";
    return 2;
  }
  try {
    const std::vector<Json> expected = ReadDocuments(argv[1]), actual = ReadDocuments(argv[2]);
    if (expected.size() != actual.size()) {
      std::cerr << expected.size() << " documents expected, " << actual.size() << " received\n";
      return 1;
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const std::string d = Difference(expected[i], actual[i], expected.size() > 1 ? "line " + std::to_string(i + 1) : "");
      if (!d.empty()) {
        std::cerr << (d.empty() ? "" : d) << "\n";
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
