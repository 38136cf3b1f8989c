#include "core/train/csv_text.h"

namespace dojo::core {

std::string csvField(std::string_view text) {
  // Plain text goes out as it is; anything with a comma or a quote is quoted.
  std::string flat(text);
  for (char& c : flat)
    if (c == '\n' || c == '\r') c = ' ';
  if (flat.find_first_of(",\"") == std::string::npos) return flat;
  std::string out = "\"";
  for (const char c : flat) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csvField(fields[i]);
  }
  return out;
}

bool splitCsvLine(std::string_view line, std::vector<std::string>& fields) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  fields.assign(1, std::string());
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    // Inside quotes: "" is a quote, a lone " closes the field's quoted part.
    if (quoted) {
      if (c != '"')
        fields.back() += c;
      else if (i + 1 < line.size() && line[i + 1] == '"')
        fields.back() += '"', ++i;
      else
        quoted = false;
      continue;
    }
    // Outside quotes: a comma ends the field, a quote opens a quoted part.
    if (c == ',')
      fields.emplace_back();
    else if (c == '"')
      quoted = true;
    else
      fields.back() += c;
  }
  return !quoted;
}

}  // namespace dojo::core
