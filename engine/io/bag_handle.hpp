#pragma once
// rosbag::Bag under one process-wide lock (internal to engine/io). A Bag loads its
// encryptor plugin through class_loader when it opens a file, and unloads it when it is
// destroyed; class_loader's loading and unloading are not safe from two threads at once
// (two studio jobs reading or writing bags together died in class_loader with "Could not
// unload library ... lib_pointer argument is null", found under ThreadSanitizer by
// tests/concurrency). Every Bag of the engine is therefore made and opened
// (openBagLocked), closed (closeBagLocked) and destroyed (BagHandle's deleter) under the
// lock. Reading and writing messages stay parallel.

#include <memory>
#include <string>

namespace rosbag {
class Bag;
}

namespace adit::io::detail {

struct BagDeleter {
  void operator()(rosbag::Bag* bag) const;
};
using BagHandle = std::unique_ptr<rosbag::Bag, BagDeleter>;

/// A Bag opened on `path` in rosbag's `mode` (rosbag::bagmode), under the lock. rosbag's
/// exceptions pass through.
BagHandle openBagLocked(const std::string& path, int mode);
/// Bag::close under the lock.
void closeBagLocked(rosbag::Bag& bag);

}  // namespace adit::io::detail
