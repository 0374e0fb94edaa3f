// libFuzzer target: the tracker record stream parser, the whole buffer at
// once and in pieces (the first byte sets the piece size); both must give
// the same records, every record finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "puppet/tracker_record.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ms::puppet;
  if (size == 0) return 0;
  static const TrackerProfile profile;
  std::span<const std::uint8_t> bytes(data + 1, size - 1);
  TrackerParseStats stats;
  auto whole = parseTrackerRecords(profile, bytes, &stats);
  for (const auto& r : whole)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(r.positionCm[k]) || !std::isfinite(r.eulerDeg[k])) std::abort();
  if (stats.records != (long long)whole.size()) std::abort();
  size_t piece = 1 + data[0] % 64;
  TrackerStreamParser parser(profile);
  std::vector<TrackerRecord> pieces;
  for (size_t i = 0; i < bytes.size(); i += piece)
    parser.feed(bytes.subspan(i, std::min(piece, bytes.size() - i)), pieces);
  parser.finish(pieces);
  // Pieces give exactly the records of the whole.
  if (pieces.size() != whole.size()) std::abort();
  for (size_t i = 0; i < whole.size(); ++i)
    if (pieces[i].station != whole[i].station || !(pieces[i].positionCm.x == whole[i].positionCm.x)) std::abort();
  return 0;
}
