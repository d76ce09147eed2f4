// BraidModel: procedural centerlines of one braid patch (Hu 2019, thesis section 4.3, Eq. 4.1).
//
// Every model is a member of one family that generalises Eq. 4.1. The n strands are symmetric
// copies of one another (thesis 4.1: "each strand is symmetric to another"): they all follow the
// same closed path in the (x, z) cross-section, phase-shifted by 2*pi/n, while advancing along the
// braiding direction y. In the natural frame (y = braiding direction, x = width, z = thickness,
// face side +z, units mm):
//
//   t   = 2*pi * y / period                      (Eq. 4.1 has y = t, i.e. period = 2*pi mm)
//   s_i = t + phase + 2*pi*i/n,                  i = 0..n-1
//   x_i = a * X(s_i),   X(s) = sin(s)                        if dwell == 0
//                       X(s) = tanh(dwell*sin s)/tanh(dwell) otherwise (strands linger in bundles)
//   z_i = b * ( sense * (sin(2 s_i) + offset * cos(s_i)) + lift * cos(2 s_i) )
//
// ThreeStrand (thesis Eq. 4.1, line ~1207): n = 3, sense = +1, offset = lift = dwell = 0, which is
//   exactly L_i: x = a sin(t + 2 pi i/3), y = t, z = b sin(2 (t + 2 pi i/3)).
// The cross-section path of Eq. 4.1 is the figure-eight Lissajous curve (sin s, sin 2s); it crosses
// itself at the origin for parameters s and s + pi, so n strands on it never collide as long as pi
// is not a multiple of 2 pi/n (n odd). The other models are chosen under that rule:
// FourStrand (text: "other braids can be similarly modeled according to how the strands are
//   woven", line ~1214): n = 4 on the figure-eight would collide (gap pi = 2 * 2pi/4). We shift the
//   self-crossing off-centre with offset = 2 sin(pi/8): the path (sin s, sin 2s + offset cos s)
//   still weaves every strand across the full width over and under, but its self-crossing now
//   joins parameters 5pi/4 apart, as far as possible from the strand spacing pi/2 (two interleaved
//   pairs, i and i+2, that pass the crossing a quarter period apart).
// DutchFiveStrand (Fig. 4.1 bottom, line ~1117: styles vary "crossing over or under"): n = 5 on
//   the figure-eight with sense = -1: each outer strand is crossed *under* the middle (the Dutch /
//   inside-out braid), the mirror in z of the over-crossing form; gap pi vs spacing 2pi/5 is safe.
// Fishtail (Fig. 4.10): two bundles that exchange thin locks. n = 7 thinner locks; dwell = 1 keeps
//   each lock longer near x = +-a (inside one bundle) and crosses it faster to the other bundle;
//   lift = 0.4 moves the crossing to the front (z > 0), where fishtail locks pass over the bundle,
//   while the bundles sit slightly behind. n odd avoids the gap-pi collision. (Larger dwell/lift
//   look more fishtail-like but pack the locks closer: dwell 2.5, lift 0.6 give r = 0.46 mm.)
//
// The thesis gives no numeric a, b; the defaults (mm) give a 3-strand braid ~31 mm wide, ~17 mm
// thick with a 60 mm period (tube radius 3.5 mm), comparable to an adult braid.
// The patch covers `periods` periods of y starting at y = 0; x and z are centred on the y axis.
// Users add their own parametric form with sampleParametricCenterlines (any callable) or sketched
// centerlines (BraidPatchJson.h).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace hairdig {

enum class BraidType { ThreeStrand, FourStrand, DutchFiveStrand, Fishtail, Custom };

const char* braidTypeName(BraidType t);   // "three-strand", "four-strand", "dutch-five-strand", "fishtail", "custom"
bool parseBraidType(const std::string& name, BraidType& out);

using Centerline = std::vector<Eigen::Vector3f>;

struct BraidModelOptions {
  BraidType type = BraidType::ThreeStrand;
  int strands = 3;             // n, number of strands / locks
  float a = 12.f;              // half width amplitude of x (mm)
  float b = 5.f;               // thickness amplitude of z (mm)
  float period = 60.f;         // y length of one full period of the pattern (mm); 2*pi gives Eq. 4.1 literally
  float phase = 0.f;           // common phase added to every strand (rad)
  float sense = 1.f;           // +1 over-crossing, -1 under-crossing (Dutch); multiplies the sin 2s term
  float offset = 0.f;          // self-crossing offset (dimensionless, times b): z += b * sense * offset * cos s
  float lift = 0.f;            // crossing lift (dimensionless, times b): z += b * lift * cos 2s
  float dwell = 0.f;           // bundle dwell sharpness of x (0 = pure sine)
  float periods = 1.f;         // patch length along y in periods
  int samplesPerPeriod = 120;  // centerline samples per strand per period (polyline vertices)
};

// The thesis-style defaults for each type (see the header comment).
BraidModelOptions defaultBraidModel(BraidType type);

// Evaluates the closed form: the point of strand i at parameter t (t = 2*pi*y/period).
Eigen::Vector3f braidModelPoint(const BraidModelOptions& o, int strand, double t);
// Unit tangent d/dt of the same curve (analytic).
Eigen::Vector3f braidModelTangent(const BraidModelOptions& o, int strand, double t);

// Strand centerlines of one patch: strands polylines of round(periods*samplesPerPeriod)+1
// points, uniformly spaced in y over [0, periods*period]. Throws std::invalid_argument for
// non-positive sizes, fewer than 2 strands or a non-finite parameter.
std::vector<Centerline> braidCenterlines(const BraidModelOptions& o);

// A user-supplied parametric form: f(strand, t) for t in [t0, t1], sampled at `samples`+1 points.
using ParametricStrand = std::function<Eigen::Vector3f(int strand, double t)>;
std::vector<Centerline> sampleParametricCenterlines(const ParametricStrand& f, int strands, double t0, double t1,
                                                    int samples);

}  // namespace hairdig
