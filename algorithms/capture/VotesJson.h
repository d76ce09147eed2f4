// VotesJson: the intermediates of chapter 3's capture as files a GUI can load.
// writeVotesJson (thesis Fig. 3.6): {"format": "hairdig-capture-votes", "version": 1,
//   "pivot": [x, y, z], "vote_space": "t (mm), 10 x Euler YXZ (rad), 100 x example index",
//   "examples": [{"example": e, "database": "c0.03_k1.5", "source_strand": s,
//                 "votes": [{"cover": c, "coords": [7 numbers], "error": E, "samples": n, "matched": C,
//                            "cover_direction": d}],   (d: +1 the cover strand runs root -> tip as
//                                                       stored, -1 reversed, 0 unknown: in no cluster)
//                 "projection": [[u, v], ...]   (each vote on the first two principal components of
//                                               this example's votes, 6-D without the index),
//                 "modes": [{"coords": [...], "projection": [u, v], "density": rho, "cluster": k or -1}]}],
//   "clusters": [{"example": e, "mode": m, "density": rho, "covers": [c, ...], "cover_directions": [d, ...]}]}
// Only examples that received votes are listed. Written atomically.
// writeCaptureInspection(dir): strands as .data files (USC-HairSalon, metres) plus index.json:
//   cover_strands.data, cluster_examples.data (T(S_e), one per cluster), cluster_covers.data (the
//   member cover strands, cluster after cluster), ribbons.data (ribbon centres), wisps.data (wisp
//   centrelines), strands.data (final); index.json gives per cluster / ribbon / wisp the strand
//   ranges in those files and the per-stage timings.
#pragma once

#include "algorithms/capture/CapturePipeline.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace hairdig {

nlohmann::ordered_json votesToJson(const CaptureResult& result);
void writeVotesJson(const std::string& path, const CaptureResult& result);
void writeCaptureInspection(const std::string& dir, const CaptureResult& result);

}  // namespace hairdig
