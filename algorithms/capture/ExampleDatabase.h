// Example strand databases of thesis Sec. 3.3 (strand simulation for robust hair capture).
// Each database fixes the natural curvature kappa1^0 and the stiffness k (6 x 3 = 18, thesis
// lines 748-753) and holds static Super-Helix strands rooted on top of the boundary sphere, grown
// at theta = 80 deg from the surface normal, for a grid of material-frame rotations phi in
// [0, 2 pi) about t(0) and lengths L in [100, 400] mm (kappa2^0 = tau^0 = 0, lines 724-745).
// Symmetry reductions: (1) the sphere/cylinder boundary and gravity are invariant under rotation
// about the vertical axis, so one root (top, azimuth 0) stands for every root on a latitude and
// strands are moved elsewhere by an exact rotation (exampleStrandsAtAzimuth); (2) r(0) on top also
// covers strands starting anywhere along the rod (thesis lines 705-708); (3) the vertical plane through
// t(0) (x = 0) is a mirror plane of boundary and gravity. A reflection maps the Darboux vector
// (kappa1, kappa2, tau) in the frame (-R m1, R m2, R t) to (kappa1, -kappa2, -tau), which with
// kappa2^0 = tau^0 = 0 leaves E unchanged, and -R m1(phi) = m1(pi - phi): the strand for pi - phi
// is the mirror image (x -> -x) of the one for phi (phi = pi/2, 3pi/2 lie in the plane), so only
// about half of the phi grid (P/2 + 1 of P for P divisible by 4) is simulated.
// Canonical frame: sphere centre at RodBoundary::centre, root r(0) = centre + R y, t(0) =
// cos(theta) y + sin(theta) (-z) (towards the back), m1(0) = cos(phi) u + sin(phi) x with u the
// unit vector orthogonal to t(0) in the y-z plane pointing up, m2(0) = t(0) x m1(0).
#pragma once

#include "algorithms/capture/SuperHelix.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hairdig {

struct ExampleDatabaseParams {
  double kappa1Rest = 0.01;  // kappa1^0, 1/mm
  double stiffness = 1.0;    // k
};

struct ExampleDatabaseOptions {
  SuperHelixOptions simulation;           // Eq. 3.2 weights and solver
  RodBoundary boundary;                   // sphere (R = 90 mm) extruded into a cylinder
  double rootAngle = 80.0;                // theta between the top normal and t(0), degrees
  double twistRest = 0.0;                 // tau^0, 1/mm (0 for natural hair)
  int phiSamples = 16;                    // phi_i = 2 pi i / phiSamples (22.5 deg; even: mirror pairs)
  double lengthMin = 100.0;               // mm
  double lengthMax = 400.0;               // mm
  int lengthSamples = 13;                 // uniform in [min, max] (25 mm steps by default)
  int pointsPerStrand = 100;              // evenly spaced in arc length (exact on the rod)
};

struct ExampleStrandInfo {
  float phi = 0;     // radians
  float length = 0;  // mm
};

struct ExampleDatabase {
  ExampleDatabaseParams params;
  Hairstyle strands;                    // canonical frame (root on top, azimuth 0)
  std::vector<ExampleStrandInfo> info;  // one per strand: strand = iL * phiSamples + iPhi
  std::uint64_t hash = 0;               // exampleDatabaseHash(params, options) it was made with
};

// The 18 (kappa1^0, k) pairs: kappa1^0 in {0.01, ..., 0.06}, k in {1, 1.5, 2}; kappa-major order.
std::vector<ExampleDatabaseParams> thesisDatabaseParameters();

// Beyond the thesis: the databases up to curvatureMax (1/mm) in the same 0.01 steps, k in {1, 1.5, 2},
// kappa-major; curvatureMax = 0.06 gives the thesis' 18, 0.12 (extended set) adds 18 with rest radii down to
// 8.3 mm (the thesis' range, radius >= 16.7 mm, cannot carry tight curls such as the curly preset's ~0.11 /mm).
// Throws InputError unless curvatureMax is in [0.01, 0.2].
std::vector<ExampleDatabaseParams> databaseParametersUpTo(double curvatureMax);

// Root r(0) and frame (m1, m2, t columns) of the canonical setup, rotated by azimuth (radians,
// about the vertical axis through the boundary centre).
Eigen::Vector3d exampleRoot(const ExampleDatabaseOptions& options);
Eigen::Matrix3d exampleRootFrame(const ExampleDatabaseOptions& options, double phi, double azimuth = 0.0);

// One strand, simulated directly (no symmetry used) for a root at the given azimuth.
std::vector<Eigen::Vector3d> simulateExampleStrand(const ExampleDatabaseParams& params,
                                                   const ExampleDatabaseOptions& options,
                                                   double phi, double length, double azimuth = 0.0);

// Copy of the database strands rotated about the vertical axis through the boundary centre.
Hairstyle exampleStrandsAtAzimuth(const ExampleDatabase& db, const ExampleDatabaseOptions& options,
                                  double azimuth);

// Simulates databases (tbb in parallel over all strands, deterministic: each strand is an
// independent minimisation). Reports progress, honours cancellation (CancelledError).
std::vector<ExampleDatabase> simulateExampleDatabases(const std::vector<ExampleDatabaseParams>& params,
                                                      const ExampleDatabaseOptions& options,
                                                      Progress& progress);

// FNV-1a hash of everything that determines the database contents (and the format version).
std::uint64_t exampleDatabaseHash(const ExampleDatabaseParams& params, const ExampleDatabaseOptions& options);

// Compact binary cache (little-endian): magic "HDEXDB\r\n", u32 version, u64 hash, f64 kappa1^0,
// f64 k, u32 strands, u32 points per strand, strands x (f32 phi, f32 L), points x 3 f32, u64
// FNV-1a of all previous bytes. Written atomically.
void writeExampleDatabase(const std::string& path, const ExampleDatabase& db);
// Throws InputError "path: reason (byte offset N)" on a malformed, truncated or corrupted file or
// when the stored hash differs from expectedHash.
ExampleDatabase readExampleDatabase(const std::string& path, std::uint64_t expectedHash);

// File name of a database in a cache folder, e.g. "examples_c0.01_k1.5.hdb".
std::string exampleDatabaseFileName(const ExampleDatabaseParams& params);

struct ExampleCacheStats {
  int loaded = 0, simulated = 0, rejected = 0;  // rejected: existing files that failed to load
};

// The per-user cache folder of the simulated databases: $XDG_CACHE_HOME/hairdig/examples, else
// $HOME/.cache/hairdig/examples (.hairdig-cache/examples without either). `hairdig simulate-db`, `capture` and `demo` share it.
std::string defaultExampleCacheDir();

// Loads each database from cacheDir (created if missing) or simulates the missing/invalid ones
// and writes them back. This is what `hairdig simulate-db` runs.
std::vector<ExampleDatabase> loadOrSimulateExampleDatabases(const std::string& cacheDir,
                                                            const std::vector<ExampleDatabaseParams>& params,
                                                            const ExampleDatabaseOptions& options,
                                                            Progress& progress,
                                                            ExampleCacheStats* stats = nullptr);

}  // namespace hairdig
