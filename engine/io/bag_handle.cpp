#include "engine/io/bag_handle.hpp"

#include <rosbag/bag.h>

#include <mutex>

namespace adit::io::detail {
namespace {

std::mutex& bagLock() {
  static std::mutex m;
  return m;
}

}  // namespace

void BagDeleter::operator()(rosbag::Bag* bag) const {
  std::lock_guard<std::mutex> lock(bagLock());
  delete bag;
}

BagHandle openBagLocked(const std::string& path, int mode) {
  std::lock_guard<std::mutex> lock(bagLock());
  // Deleting a Bag would take the lock again: a failed open is destroyed here, under it.
  std::unique_ptr<rosbag::Bag> bag = std::make_unique<rosbag::Bag>();
  bag->open(path, static_cast<uint32_t>(mode));
  return BagHandle(bag.release());
}

void closeBagLocked(rosbag::Bag& bag) {
  std::lock_guard<std::mutex> lock(bagLock());
  bag.close();
}

}  // namespace adit::io::detail
