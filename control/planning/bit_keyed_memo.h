#pragma once
// A memo of a pure function's recent values, keyed by the bits of its N double arguments, in
// 2^SlotBits slots (a newer key takes an older one's slot). A hit is what the function returns
// for those arguments, so a search that uses it decides exactly what it decides without: the
// route planner's distances, pose clearances and motion checks (route_planner.cc,
// dubins_depth_space.h). Not thread-safe: one search's scratch.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace auvsim {

template <std::size_t N, class Value, int SlotBits = 12>
class BitKeyedMemo {
 public:
  using Key = std::array<double, N>;

  template <class Compute>
  Value Get(const Key& key, const Compute& compute) {
    Slot& slot = slots_[SlotOf(key)];
    if (slot.filled && std::memcmp(slot.key.data(), key.data(), sizeof(Key)) == 0)
      return slot.value;
    slot = {true, key, compute()};
    return slot.value;
  }

 private:
  struct Slot {
    bool filled = false;
    Key key{};
    Value value{};
  };
  static std::size_t SlotOf(const Key& key) {
    std::uint64_t h = 0;
    for (const double v : key) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof(bits));
      h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
    }
    return static_cast<std::size_t>(h >> (64 - SlotBits));
  }
  std::vector<Slot> slots_ = std::vector<Slot>(std::size_t{1} << SlotBits);
};

}  // namespace auvsim
