// HairstyleSynthesizer: procedural ground-truth hairstyles on a head (the yardstick that every
// capture stage is measured against). Method (in the head's local frame, mm, y up, face +z):
// roots are stratified area-uniform scalp samples (ScalpSampler); every strand grows from its
// root along the scalp normal, bends toward a per-preset combed direction (parting, swept back,
// bangs forward, gathered to a ponytail band) and toward gravity with a bending length, and is
// pushed out of a signed-distance grid of the head mesh (MeshDistance) at every step, so it slides
// over the scalp, ears and shoulders. Strands form wisps: each follows the nearest of `clumps`
// guide strands with a clumping pull that grows toward the tip, and inherits the wisp's length
// factor, wave phase and curl phase (wave = planar sine in the hair sheet, curl = helix around the
// wisp centre line); per-strand low-frequency jitter, then alternating smoothing and collision
// projection, then arc-length resampling. Parallel (oneTBB) and deterministic: every random draw
// comes from itemRng(seed, strand or wisp index), so the bytes do not depend on the thread count.
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

struct HairstyleSynthOptions {
  // One of hairstylePresetNames() (resources/synth/presets.json): straight-short, straight-long,
  // wavy, curly, bob-bangs, bob, ponytail.
  std::string preset = "straight-long";
  std::size_t strands = 10000;         // number of strands
  std::size_t samplesPerStrand = 100;  // points per strand (root -> tip), >= 2
  std::uint64_t seed = 1;

  // Per-preset knobs; an unset value takes the preset's default (resources/synth/presets.json).
  // Strand length (mm, arc length of the wisp centre line): straight-short 70, straight-long 420,
  // wavy 380, curly 280, bob-bangs 400 (upper bound; bob and bangs are cut by height),
  // ponytail 280 (the tail below the band).
  std::optional<float> length;
  std::optional<float> lengthVariation;  // relative std-dev of the per-wisp length factor (0.08; short 0.12)
  std::optional<float> waveAmplitude;    // mm, planar wave in the hair sheet (wavy 9, others 0)
  std::optional<float> wavePeriod;       // mm of strand per wave (wavy 75)
  std::optional<float> curlRadius;       // mm, helix radius (curly 7, others 0)
  std::optional<float> curlPeriod;       // mm of strand per turn (curly 26)
  // The second curl model (CurlModel.h): with curlWander > 0 the curl is a helix around an axis
  // that wanders curlWander mm off the wisp's guide (one cycle per curlWanderPeriod mm of strand),
  // its radius and period varying by curlVariation along the strand. 0: the fixed helix above.
  float curlWander = 0.f;                // mm (style key curl_wander_mm)
  float curlWanderPeriod = 70.f;         // mm (curl_wander_period_mm)
  float curlVariation = 0.f;             // relative, [0, 0.9] (curl_variation)
  std::optional<std::size_t> clumps;     // wisps (guide strands): strands / 25 by default, >= 1
  std::optional<float> clumpStrength;    // [0,1] pull of a strand toward its wisp at the tip (0.55; curly 0.8)
  // mm, the hair layer's thickness: each strand keeps a random offset in [0, volume] from the scalp
  // (4; wavy 5; curly 6; bob 3; ponytail 1.5; real hair stands 10-40 mm off the scalp).
  std::optional<float> volume;
  std::optional<float> bendLength;       // mm, how fast a strand turns toward its combed direction (10)
  std::optional<float> gravity;          // weight of gravity against the comb (long 1, short 0.25, curly 0.6)
  float margin = 1.5f;                   // mm, minimum distance kept from the head and body surface
  float jitter = 0.8f;                   // mm, per-strand low-frequency deviation from its wisp
  // bob-bangs: height (local y, mm) of the bob's cut at the sides (it tilts 0.2 mm lower per mm
  // toward the face) and of the bangs' cut over the forehead.
  float bobCutHeight = -95.f;
  float bangsCutHeight = 20.f;
  // A side-swept fringe (any preset but ponytail): the wisps rooted at the front hairline (the
  // bob's bangs region) are combed forward, down and sideways, toward local +x by this much per
  // unit forward (negative: toward -x), and cut at bangsCutHeight where they fall in front of the
  // forehead; at the side they run on to their length. Unset: no fringe, except bob-bangs, whose
  // bangs fall straight (0.25 x the root's side).
  std::optional<float> fringeSweep;
  // Fringe wisps also sweep away from the face's centre line by this much per unit forward
  // (sideways = fringeSweep + fringeSplay x the root's side in [-1, 1]): a curtain fringe with
  // fringeSweep 0 and fringeSplay ~1. Unset: 0 (bob-bangs without fringeSweep: 0.25).
  std::optional<float> fringeSplay;
  // Parting (not ponytail): local x (mm) of the line the hair is combed away from (unset: 0, the
  // centre), and how strongly it is combed sideways away from it (unset: 1; 0: combed straight
  // back, no parting).
  std::optional<float> partingX;
  std::optional<float> partingStrength;
  // Layers: wisps rooted higher on the head are shorter by up to this fraction (0..0.9; unset: 0),
  // length factor 1 - layering x smoothstep(-20 mm, 100 mm, root height).
  std::optional<float> layering;
  // ponytail: the band position in the head's local frame; unset = 12 mm behind the back of the
  // head at local y = 30 (found by a ray along +z). bandRadius: mm radius of the gathered bundle.
  std::optional<Eigen::Vector3f> ponytailBand;
  float bandRadius = 8.f;
};

std::vector<std::string> hairstylePresetNames();

// Synthesises options.strands strands of options.samplesPerStrand points in WORLD coordinates
// (head.transform applied; lengths are world mm). Throws InputError for an unknown preset (the
// message lists the valid ones), samplesPerStrand < 2, or a head without scalp faces.
// Reports progress and polls cancellation (CancelledError).
Hairstyle synthesizeHairstyle(const HeadModel& head, const HairstyleSynthOptions& options, Progress& progress);

// A preset with its default parameters on the default head (tests, benchmarks, examples).
Hairstyle synthesizePreset(const std::string& preset, std::size_t strands, std::uint64_t seed = 1);

// The band point used for the ponytail preset on this head (local frame), see ponytailBand.
Eigen::Vector3f defaultPonytailBand(const HeadModel& head);

}  // namespace hairdig
