#pragma once
/// The description of one trace.csv column (name, unit, quantity, meaning),
/// as written to schema.json: the trace recorder's own columns and those a
/// disturbance adds are described the same way.
#include <string>

namespace fivelink::harness {

/// One trace column, as written to schema.json.
struct TraceColumn {
  std::string name, unit, quantity, meaning;
  int index = 0;
  std::string foot, axis, joint, coordinate;
};

}  // namespace fivelink::harness
