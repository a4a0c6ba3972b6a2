#include "json_support.h"

#include <algorithm>
#include <unordered_map>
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

std::optional<DuplicateKey> duplicateKeyAt(std::string_view text) {
  struct Frame {
    bool object = false;
    bool expectingKey = false;
    std::unordered_map<std::string_view, std::size_t> keys;  // a hostile object may hold a million keys
  };
  std::vector<Frame> frames;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t start = i;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
      }
      if (!frames.empty() && frames.back().object && frames.back().expectingKey) {
        Frame& frame = frames.back();
        const std::string_view key = text.substr(start + 1, std::min(i, text.size()) - start - 1);
        const auto [seen, added] = frame.keys.emplace(key, start);
        if (!added) return DuplicateKey{std::string(key), seen->second, start};
        frame.expectingKey = false;
      }
    } else if (c == '{') {
      frames.push_back({true, true, {}});
    } else if (c == '[') {
      frames.push_back({false, false, {}});
    } else if ((c == '}' || c == ']') && !frames.empty()) {
      frames.pop_back();
    } else if (c == ',' && !frames.empty() && frames.back().object) {
      frames.back().expectingKey = true;
    }
  }
  return std::nullopt;
}

std::size_t lineAt(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, std::min(offset, text.size()));
  return 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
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
