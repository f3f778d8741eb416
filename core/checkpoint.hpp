#pragma once
// Checkpoint and restart of the full engine state in HDF5: disks (forces included), walls,
// clock and every contact's history. A restarted run continues bit-identically.
#include <map>
#include <string>

#include "core/world.hpp"

namespace regolith::core {

inline constexpr std::int64_t kCheckpointSchema = 1;

// Writes to `path` atomically (a temporary name, then rename). `attributes` are stored as
// string attributes of the root (run id, parameters...).
void writeCheckpoint(const World& world, const std::string& path,
                     const std::map<std::string, std::string>& attributes = {});

// Restores into a world already set up with the same walls (drivers and model are the
// scenario's). Throws std::runtime_error naming the file on any mismatch.
void readCheckpoint(World& world, const std::string& path);

std::map<std::string, std::string> readCheckpointAttributes(const std::string& path);

// Just the disks of a checkpoint (to start another stage from a stored packing).
Particles readCheckpointParticles(const std::string& path);

}  // namespace regolith::core
