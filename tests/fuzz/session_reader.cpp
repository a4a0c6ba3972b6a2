#include "session_reader.h"

#include "session_file.h"

#include <QByteArray>
#include <QString>

namespace symskel::fuzz {

const FuzzReader& sessionReader() {
  static const FuzzReader reader{
      "session", "fuzz.symskel", {[](std::string_view bytes, const std::string& file) {
        static_cast<void>(gui::parseSessionFile(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())),
                                                QString::fromStdString(file)));
      }}};
  return reader;
}

}  // namespace symskel::fuzz
