// The PostgreSQL store when libpq was not found at build time.
#include "motion/library_pg.h"

namespace ms {

Expected<std::unique_ptr<Library>> openPgLibrary(const std::string& uri, LibraryMode) {
  return Error{printableLocation(uri), 0, "--db",
               "this motionsketch was built without PostgreSQL (install libpq-dev and rebuild)"};
}

}  // namespace ms
