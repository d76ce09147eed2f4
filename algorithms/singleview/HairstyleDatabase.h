// HairstyleDatabase: the example hairstyles of thesis sec. 5.2, aligned to the standard head
// (the default head, mm, y up, face +z).
//
// Building one example (buildDatabaseExample): the source strands are resampled uniformly by arc
// length (resamplePoints per strand); a directed 3-D orientation field is built from them and
// diffused into the whole volume (common/OrientationField, Wang et al. / Paris et al.); the hair
// volume is the set of cells the source strands pass through, dilated by occupancyDilation cells;
// regrowStrands strands (thesis: 10 000) are grown through the field inside that volume from
// uniformly distributed scalp roots (common/ScalpSampler + common/StrandGrower, kept off the head
// by its signed distance). Each example finally keeps storedStrands of the regrown strands,
// resampled to storedPoints points: these are the retrieval features (Eq. 5.1-5.2 project them)
// and the samples the combination rebuilds the example's field from (Eq. 5.3-5.5). The database
// is doubled by mirroring every example in the head's symmetry plane (x -> -x).
//
// The built-in default database is synthesised from synth's presets by its recipe: that code is
// algorithms/database/ (DefaultDatabase, DatabaseRecipe), so this chapter needs no generator.
//
// Cache file (little-endian, written atomically): magic "HDHSDB\r\n", u32 version, u64 build hash,
// u32 flags (bit 0: mirrored copies are implied), u32 example count, u32 head fingerprint; then per
// stored (non-mirrored) example: u32 name length + bytes, u32 strand count, u32 points per strand,
// float32 x y z per point. Mirrored copies are recreated when reading.
#pragma once

#include "io/StrandIO.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hairdig {

struct HairstyleDatabaseOptions {
  std::size_t resamplePoints = 64;    // points per source strand after uniform resampling
  float fieldVoxelMm = 6.f;           // cell of the example's 3-D orientation field (mm)
  int occupancyDilation = 1;          // cells added around the source strands' cells for the hair volume
  std::size_t regrowStrands = 10000;  // strands regrown from uniform scalp roots (thesis: 10 000)
  std::size_t storedStrands = 2000;   // of those, kept per example for retrieval / combination
  std::size_t storedPoints = 24;      // points per kept strand (uniform by arc length)
  float growStepMm = 2.f;             // integration step of the regrowth (mm)
  bool mirror = true;                 // add x to -x copies (thesis: 343 styles, 686 examples)
  std::uint64_t seed = 1;             // scalp roots and the kept subset
};

struct DatabaseExample {
  std::string name;
  bool mirrored = false;
  Hairstyle strands;   // storedStrands x storedPoints, standard-head frame (mm)
};

struct HairstyleDatabase {
  std::vector<DatabaseExample> examples;
  std::uint64_t hash = 0;            // hash of the build parameters and sources
  std::uint32_t headFingerprint = 0;
  std::size_t size() const { return examples.size(); }
  bool empty() const { return examples.empty(); }
};

// A cheap fingerprint of a head (vertex/face counts and bounds), stored so a database built for one
// standard head is not used with another.
std::uint32_t headFingerprint(const HeadModel& head);

// One example (not mirrored) from source strands aligned to `head`. Throws InputError when no
// strand could be regrown (e.g. the strands are not near the head's scalp).
DatabaseExample buildDatabaseExample(const Hairstyle& source, const std::string& name, const HeadModel& head,
                                     const HairstyleDatabaseOptions& options, std::uint64_t exampleSeed,
                                     Progress& progress);

// The mirrored (x -> -x) copy of an example.
DatabaseExample mirrorExample(const DatabaseExample& e);

// Every importable strand file of a folder (sorted by name), aligned to the standard head.
// Throws InputError when the folder has no strand file or a file is unreadable.
HairstyleDatabase buildDatabaseFromFolder(const std::string& folder, const ImportOptions& import, const HeadModel& head,
                                          const HairstyleDatabaseOptions& options, Progress& progress);

// The hash of the build options and of the build code's revision (bumped whenever the build
// changes its results): every database hash starts from it.
std::uint64_t databaseOptionsHash(const HairstyleDatabaseOptions& options);

void writeHairstyleDatabase(const std::string& path, const HairstyleDatabase& db);
// Throws InputError naming the file (bad magic, version, truncation, NaN, hash mismatch when
// expectedHash is given).
HairstyleDatabase readHairstyleDatabase(const std::string& path, std::optional<std::uint64_t> expectedHash = {});

}  // namespace hairdig
