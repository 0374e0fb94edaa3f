// libFuzzer target: a --db location made printable (motion/library.h
// printableLocation), as a mistyped or hostile $MOTIONSKETCH_DB would present
// it. The printable form only ever drops parts (never longer than the input),
// keeps a file path as it is, and has no "user:password@" left in a server URI.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "motion/library.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::string out = ms::printableLocation(in);
  if (out.size() > in.size()) std::abort();
  if (!ms::isServerLocation(in)) {
    if (out != in) std::abort();
    return 0;
  }
  // The authority of the result holds no password.
  const size_t scheme = out.find("://") + 3;
  size_t end = out.find_first_of("/?#", scheme);
  if (end == std::string::npos) end = out.size();
  const std::string authority = out.substr(scheme, end - scheme);
  if (size_t at = authority.rfind('@');
      at != std::string::npos && authority.substr(0, at).find(':') != std::string::npos)
    std::abort();
  return 0;
}
