// The head's overturning over a run (analysis/head_overturn.h, conclusion 5), as the flow analyses record
// it at every output time: the rows of head_overturn.csv, the zones the turnover remembers, and the sums
// behind the headline numbers. Saved into and restored from every checkpoint with the analyses, so that a
// resumed run counts the same events.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/head_overturn.h"
#include "io/binary_stream.h"
#include "io/table_writer.h"
#include "model/bed_geometry.h"
#include "model/particle_state.h"

namespace debrisbox {

class HeadOverturnSeries {
 public:
  // The head is the front-most `head_count` particles of the mass (the segregation's head size).
  explicit HeadOverturnSeries(int head_count);

  // One output time.
  void record(double time, const ParticleState& state, const Bed& bed, Vec2d d);

  // head_overturn.csv without its provenance line: the header and one row per recorded time.
  const std::string& csv() const { return csv_.text(); }
  // analysis.head_overturn of summary.json.
  nlohmann::json summary() const;

  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  int head_count_;
  TableText csv_;
  HeadZones zones_;        // empty until the first row
  HeadTurnover turnover_;  // since the start
  // Rows whose head moves at 1 m/s or more, and the sums over them.
  std::int64_t moving_rows_ = 0, forward_rows_ = 0;
  double rotation_sum_ = 0.0, shear_sum_ = 0.0;
  double bed_gap_ = 0.0;  // m, of the last row
};

}  // namespace debrisbox
