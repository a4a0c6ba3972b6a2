#include "json_support.h"

#include <vector>

namespace symskel::io::json_support {

std::optional<std::size_t> tooDeepAt(std::string_view text) {
  std::size_t depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

std::string tooDeepMessage() {
  return "nesting deeper than " + std::to_string(kMaxDepth) + " levels of arrays and objects";
}

namespace {

/// Appends `value` to `out` until `out` holds `limit` characters; `truncated` is set when something was left
/// out. Recursion ends by the budget: every level writes at least one character.
void appendExcerpt(const nlohmann::json& value, std::string& out, std::size_t limit, bool& truncated) {
  if (out.size() >= limit) {
    truncated = true;
    return;
  }
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    // Only the part that can be shown is serialised (cut at a character boundary of UTF-8).
    std::size_t cut = std::min(text.size(), limit - out.size());
    while (cut < text.size() && cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    out += nlohmann::json(text.substr(0, cut)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (cut < text.size()) {
      out.pop_back();  // the closing quote of the cut string
      truncated = true;
    }
    return;
  }
  if (!value.is_structured()) {
    out += value.dump();
    return;
  }
  const bool object = value.is_object();
  out += object ? '{' : '[';
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (out.size() >= limit) {
      truncated = true;
      return;
    }
    if (!first) out += ',';
    first = false;
    if (object) {
      appendExcerpt(nlohmann::json(it.key()), out, limit, truncated);
      out += ':';
    }
    appendExcerpt(*it, out, limit, truncated);
    if (truncated) return;
  }
  out += object ? '}' : ']';
}

}  // namespace

std::string excerpt(const nlohmann::json& value, std::size_t limit) {
  std::string out;
  bool truncated = false;
  appendExcerpt(value, out, limit, truncated);
  if (!truncated && out.size() <= limit) return out;
  return out.substr(0, limit) + "...";
}

}  // namespace symskel::io::json_support
