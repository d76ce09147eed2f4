// CurlModel: the second curl model of the hairstyle generator, a helix around a WANDERING axis
// (so that capture can be checked on curls that the generator of its example databases did not
// make). The first model (HairstyleSynthesizer, curl_radius_mm / curl_period_mm) is a helix of fixed
// radius and period about the wisp's guide strand: offset r (cos th N + sin th B), th = 2 pi s / P
// + phase, in the guide's frame (N, B) at arc length s. This one, on when curl_wander_mm > 0:
//   axis(s)  = W ramp(s) (sin(2 pi s / Lw + q1) N + sin(2 pi s / (1.37 Lw) + q2) B)
//   r(s)     = r (1 + v sin(2 pi s / Lr + q3))
//   th(s)    = phase + 2 pi int_0^s du / (P (1 + v sin(2 pi u / Lp + q4)))
//   offset   = axis(s) + ramp(s) r(s) (cos th N + sin th B)
// W = curl_wander_mm, Lw = curl_wander_period_mm, v = curl_variation; Lr, Lp and the phases q1..q4
// are drawn per wisp (every strand of a wisp wanders with it), ramp = smoothstep over the first
// 30 mm (the root stays on the scalp). So the curl's centre line bends off the wisp's guide, and
// radius and pitch vary along the strand, unlike the fixed helix the capture's helix fit and
// example databases assume.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace hairdig {

struct WanderingCurlParams {
  float radiusMm = 0;         // mean helix radius (mm)
  float periodMm = 26;        // mean strand length per turn (mm)
  float wanderMm = 0;         // amplitude of the axis' wander off the guide (mm; 0 = model off)
  float wanderPeriodMm = 70;  // strand length per wander cycle (mm)
  float variation = 0;        // relative variation of radius and period along the strand [0, 0.9]
};

// Per-wisp draws of the model (deterministic from the wisp's seed).
struct WanderingCurlWisp {
  float q[4] = {0, 0, 0, 0};      // phases (rad)
  float radiusCycleMm = 100;      // Lr
  float periodCycleMm = 100;      // Lp
};

WanderingCurlWisp drawWanderingCurlWisp(std::uint64_t wispSeed);

// Offsets in the guide frame, (n coefficient, b coefficient) per sample, for the arc lengths `s`
// (mm, increasing from 0), the wisp's draws, the strand's phase (rad) and amplitude factor, and
// `unit` (local mm per world mm, as HairstyleSynthesizer scales every length).
std::vector<Eigen::Vector2f> wanderingCurlOffsets(const std::vector<float>& s, const WanderingCurlParams& p,
                                                  const WanderingCurlWisp& w, float phase, float amplitude, float unit);

}  // namespace hairdig
