#include "algorithms/singleview/MaskCoverage.h"

#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace hairdig {

MaskCells maskCells(const Photo& mask, int cellPx) {
  if (mask.empty() || mask.width <= 0 || mask.height <= 0) throw InputError("hair mask: empty");
  if (cellPx < 1) throw InputError("mask coverage: the cell size must be at least 1 pixel");
  MaskCells c;
  c.cellPx = cellPx;
  c.nx = (mask.width + cellPx - 1) / cellPx;
  c.ny = (mask.height + cellPx - 1) / cellPx;
  std::vector<int> count(std::size_t(c.nx) * std::size_t(c.ny), 0), area(count.size(), 0);
  for (int y = 0; y < mask.height; ++y) {
    const std::uint8_t* row = mask.row(y);
    for (int x = 0; x < mask.width; ++x) {
      const std::size_t i = std::size_t(y / cellPx) * std::size_t(c.nx) + std::size_t(x / cellPx);
      ++area[i];
      count[i] += row[std::size_t(x) * std::size_t(mask.channels)] != 0;
    }
  }
  c.hair.assign(count.size(), 0);
  for (std::size_t i = 0; i < count.size(); ++i) {
    c.hair[i] = count[i] == 0 ? 0 : 2 * count[i] >= area[i] ? 2 : 1;
    c.hairCells += c.hair[i] == 2;
  }
  return c;
}

std::vector<MaskCoverage> examplesMaskCoverage(const ProjectedDatabase& pd, std::span<const int> examples,
                                               const MaskCells& cells, const HeadDepthMap* headDepth) {
  std::vector<MaskCoverage> out(examples.size());
  if (!pd.database || cells.hairCells == 0) return out;
  const float cell = float(cells.cellPx), step = 0.5f * cell;
  tbb::parallel_for(std::size_t(0), examples.size(), [&](std::size_t q) {
    const int e = examples[q];
    if (e < 0 || std::size_t(e) >= pd.database->size()) return;
    const Hairstyle& h = pd.database->examples[std::size_t(e)].strands;
    const auto& pts = pd.points[std::size_t(e)];
    std::vector<std::uint8_t> hit(cells.hair.size(), 0);
    const float width = cell * float(cells.nx), height = cell * float(cells.ny);
    auto mark = [&](const Eigen::Vector2f& p) {  // tested in floats first: no int conversion out of range
      if (!(p.x() >= 0.f && p.y() >= 0.f && p.x() < width && p.y() < height)) return;
      const int x = std::min(cells.nx - 1, int(p.x() / cell)), y = std::min(cells.ny - 1, int(p.y() / cell));
      hit[std::size_t(y) * std::size_t(cells.nx) + std::size_t(x)] = 1;
    };
    std::vector<std::uint8_t> visible(h.pointCount(), 1);
    if (headDepth)
      for (std::size_t k = 0; k < h.pointCount(); ++k) visible[k] = !headDepth->occluded(pd.camera, h.points()[k]);
    for (std::size_t s = 0; s < h.strandCount(); ++s)
      for (std::size_t k = h.strandBegin(s); k + 1 < h.strandEnd(s); ++k) {
        if (!visible[k] || !visible[k + 1]) continue;
        const Eigen::Vector2f a = pts[k], b = pts[k + 1];
        const float len = (b - a).norm();
        if (!(len < 4.f * float(cells.nx + cells.ny) * cell)) continue;  // behind the camera (far sentinel) or absurd
        const int n = std::max(1, int(std::ceil(len / step)));
        for (int t = 0; t <= n; ++t) mark(a + (b - a) * (float(t) / float(n)));
      }
    std::size_t covered = 0, spilled = 0;
    for (std::size_t i = 0; i < hit.size(); ++i) {
      covered += hit[i] && cells.hair[i] == 2;
      spilled += hit[i] && cells.hair[i] == 0;
    }
    out[q].coverage = double(covered) / double(cells.hairCells);
    out[q].spill = double(spilled) / double(cells.hairCells);
  });
  return out;
}

}  // namespace hairdig
