#include "console.h"

#include <unistd.h>

#include <cctype>
#include <iostream>

namespace symskel::cli {

std::string oneLine(std::string_view message) {
  std::string line;
  line.reserve(message.size());
  bool pendingSpace = false;
  for (const char c : message) {
    if (c == '\n' || c == '\r' || c == '\t') {
      pendingSpace = !line.empty();
      continue;
    }
    if (pendingSpace && c != ' ') line += ' ';
    pendingSpace = false;
    line += c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

void printError(std::string_view message) { std::cerr << "symskel: error: " << oneLine(message) << '\n'; }

void printHint(std::string_view message) { std::cerr << "symskel: hint: " << oneLine(message) << '\n'; }
void printWarning(std::string_view message) { std::cerr << "symskel: warning: " << oneLine(message) << '\n'; }

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

}  // namespace symskel::cli
