#include "engine/core/sensor_data.hpp"

namespace adit::core {

const char* toString(LidarLayout layout) {
  switch (layout) {
    case LidarLayout::Ouster: return "ouster (t uint32 ns, ring)";
    case LidarLayout::Velodyne: return "velodyne (ring, time float32 s)";
    case LidarLayout::TimestampF64: return "timestamp float64 s (hesai/livox)";
    case LidarLayout::Unknown: break;
  }
  return "xyz only (no per-point time)";
}

}  // namespace adit::core
