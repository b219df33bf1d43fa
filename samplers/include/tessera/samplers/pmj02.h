#pragma once
// Progressive multi-jittered (0,2) sequences with blue-noise selection (pmj02bn; Christensen,
// Kensler and Kilpatrick 2018, the tables behind pbrt-v4's PMJ02BNSampler), generated here.
//
// The sequence is built progressively, one power-of-two stage at a time: given the first
// n = 2^m points (a (0,m,2)-net), points n .. 2n-1 are placed one by one so that the first 2n
// points form a (0,m+1,2)-net: a new point must fall into a still empty elementary interval
// of every shape 2^a x 2^(m+1-a), a = 0..m+1. The valid cells of the 2n x 2n grid are found
// per free fine column by a depth-first search over the bits of the row (each bit fixes the
// interval of one more shape; Pharr 2019's observation that the constraints nest this way).
// Blue noise: of up to `candidates` valid positions (random cells, uniform inside the cell)
// the one farthest from the points placed so far (toroidal distance) is taken.
// Every power-of-two prefix is therefore a (0,m,2)-net, and every prefix is well spread.
//
// Coordinates are 32-bit fixed point (value * 2^-32), so a random digital shift (xor of the
// bits) keeps every elementary interval count: the sampler's randomisation.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tessera::samplers {

struct FixedPoint2 {
    uint32_t x = 0, y = 0;
};

// The first `count` points (count >= 1) of the pmj02bn sequence chosen by `seed`. The first k
// points do not depend on count. False with *error if a stage found no valid position (not
// observed; the stage is retried with other random choices first).
bool GeneratePmj02bn(size_t count, uint64_t seed, int candidates,
                     std::vector<FixedPoint2>* points, std::string* error);

// The process-wide pmj02bn sequences the sampler uses (kPmj02bnSets fixed sequences, like
// pbrt's tables, generated on first use): a snapshot holding at least `minCount` points of
// sequence `set` (rounded up to a power of two). Thread-safe; snapshots are never modified.
constexpr int kPmj02bnSets = 5;
constexpr int kPmj02bnCandidates = 10;
std::shared_ptr<const std::vector<FixedPoint2>> Pmj02bnSequence(int set, size_t minCount);

}  // namespace tessera::samplers
