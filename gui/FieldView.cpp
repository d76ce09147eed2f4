#include "gui/FieldView.h"

#include "gui/SceneBuilder.h"

#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hairdig {

namespace {

// Accumulates points, colours, lines and quads for one poly data.
struct PolyBuilder {
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkUnsignedCharArray> colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkCellArray> polys = vtkSmartPointer<vtkCellArray>::New();

  PolyBuilder() {
    colors->SetName("colors");
    colors->SetNumberOfComponents(3);
  }
  vtkIdType add(const Eigen::Vector3f& p, const Eigen::Vector3f& c) {
    const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), p.z());
    const unsigned char rgb[3] = {static_cast<unsigned char>(std::clamp(c.x(), 0.f, 1.f) * 255.f + 0.5f),
                                  static_cast<unsigned char>(std::clamp(c.y(), 0.f, 1.f) * 255.f + 0.5f),
                                  static_cast<unsigned char>(std::clamp(c.z(), 0.f, 1.f) * 255.f + 0.5f)};
    colors->InsertNextTypedTuple(rgb);
    return id;
  }
  void line(const std::vector<vtkIdType>& ids) {
    if (ids.size() < 2) return;
    lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
  }
  vtkSmartPointer<vtkPolyData> finish() {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    if (lines->GetNumberOfCells() > 0) poly->SetLines(lines);
    if (polys->GetNumberOfCells() > 0) poly->SetPolys(polys);
    poly->GetPointData()->SetScalars(colors);
    return poly;
  }
};

Eigen::Vector3f orientationColor(const Eigen::Vector3f& d) {
  const float n = d.norm();
  if (!(n > 1e-9f)) return Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  // Slightly lifted so dark axes (pure blue) still read on the dark background.
  return (0.15f * Eigen::Vector3f::Ones() + 0.85f * d.cwiseAbs() / n).cwiseMin(1.f);
}

// The two in-slice axes of a slice normal.
void sliceAxes(int axis, int& u, int& v) {
  u = axis == 0 ? 1 : 0;
  v = axis == 2 ? 1 : 2;
}

Eigen::Vector3i cellOn(int axis, int slice, int a, int b) {
  int u, v;
  sliceAxes(axis, u, v);
  Eigen::Vector3i c;
  c[axis] = slice;
  c[u] = a;
  c[v] = b;
  return c;
}

template <typename T>
void addOutline(PolyBuilder& pb, const Grid3<T>& g, int axis, int slice) {
  int u, v;
  sliceAxes(axis, u, v);
  const Eigen::Vector3i dims(g.nx(), g.ny(), g.nz());
  const float h = 0.5f * g.voxelSize();
  Eigen::Vector3f lo = g.cellCenter(0, 0, 0) - Eigen::Vector3f::Constant(h);
  Eigen::Vector3f hi = g.cellCenter(dims.x() - 1, dims.y() - 1, dims.z() - 1) + Eigen::Vector3f::Constant(h);
  const float w = g.origin()[axis] + g.voxelSize() * float(slice);
  const Eigen::Vector3f grey(0.55f, 0.58f, 0.62f);
  std::vector<vtkIdType> ids;
  const float cu[5] = {lo[u], hi[u], hi[u], lo[u], lo[u]}, cv[5] = {lo[v], lo[v], hi[v], hi[v], lo[v]};
  for (int k = 0; k < 5; ++k) {
    Eigen::Vector3f p;
    p[axis] = w;
    p[u] = cu[k];
    p[v] = cv[k];
    ids.push_back(pb.add(p, grey));
  }
  pb.line(ids);
}

// One quad per cell of the settings' slice, coloured by colourOf(cell, colour) (cells for which it
// returns false are left out), and the slice's outline.
template <typename T, typename ColourOf>
void addSliceQuads(PolyBuilder& pb, const Grid3<T>& g, const FieldViewSettings& s, ColourOf colourOf) {
  const int axis = std::clamp(s.axis, 0, 2);
  const Eigen::Vector3i dims(g.nx(), g.ny(), g.nz());
  const int slice = fieldSliceIndex(dims[axis], s.position);
  int u, v;
  sliceAxes(axis, u, v);
  const float h = 0.5f * g.voxelSize();
  const float du[4] = {-h, h, h, -h}, dv[4] = {-h, -h, h, h};
  for (int b = 0; b < dims[v]; ++b)
    for (int a = 0; a < dims[u]; ++a) {
      const Eigen::Vector3i c = cellOn(axis, slice, a, b);
      Eigen::Vector3f col;
      if (!colourOf(c, col)) continue;
      const Eigen::Vector3f centre = g.cellCenter(c.x(), c.y(), c.z());
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3f p = centre;
        p[u] += du[k];
        p[v] += dv[k];
        ids[k] = pb.add(p, col);
      }
      pb.polys->InsertNextCell(4, ids);
    }
  addOutline(pb, g, axis, slice);
}

// Unit field direction at p aligned with `ref` (zero when the field vanishes there or p is outside).
Eigen::Vector3f fieldDirection(const VectorGrid& g, const Eigen::Vector3f& p, const Eigen::Vector3f& ref) {
  const Eigen::Vector3f q = g.toGrid(p);
  if ((q.array() < -0.5f).any() || q.x() > float(g.nx()) - 0.5f || q.y() > float(g.ny()) - 0.5f ||
      q.z() > float(g.nz()) - 0.5f)
    return Eigen::Vector3f::Zero();
  // Sign-align the eight corners with the reference before blending (undirected fields).
  const Eigen::Vector3f c = q.cwiseMax(Eigen::Vector3f::Zero())
                                .cwiseMin(Eigen::Vector3f(float(g.nx() - 1), float(g.ny() - 1), float(g.nz() - 1)));
  const int x0 = std::min(int(c.x()), std::max(g.nx() - 2, 0)), y0 = std::min(int(c.y()), std::max(g.ny() - 2, 0)),
            z0 = std::min(int(c.z()), std::max(g.nz() - 2, 0));
  const float fx = c.x() - float(x0), fy = c.y() - float(y0), fz = c.z() - float(z0);
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  Eigen::Vector3f r = ref;
  for (int k = 0; k < 8; ++k) {
    const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
    const int x = std::min(x0 + dx, g.nx() - 1), y = std::min(y0 + dy, g.ny() - 1), z = std::min(z0 + dz, g.nz() - 1);
    Eigen::Vector3f d = g.at(x, y, z);
    if (r.squaredNorm() == 0.f && d.squaredNorm() > 0.f) r = d;
    if (d.dot(r) < 0.f) d = -d;
    const float w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
    sum += w * d;
  }
  const float n = sum.norm();
  return n > 1e-6f ? Eigen::Vector3f(sum / n) : Eigen::Vector3f::Zero();
}

}  // namespace

int fieldSliceIndex(int cells, float position) {
  if (cells <= 0) return 0;
  return std::clamp(int(std::lround(std::clamp(position, 0.f, 1.f) * float(cells - 1))), 0, cells - 1);
}

vtkSmartPointer<vtkPolyData> vectorFieldPolyData(const VectorGrid& g, const FieldViewSettings& s) {
  PolyBuilder pb;
  if (g.size() == 0) return pb.finish();
  const int axis = std::clamp(s.axis, 0, 2);
  const Eigen::Vector3i dims(g.nx(), g.ny(), g.nz());
  const int slice = fieldSliceIndex(dims[axis], s.position);
  int u, v;
  sliceAxes(axis, u, v);
  const int stride = std::max(1, s.stride);
  const float step = 0.5f * g.voxelSize();
  const int halfSteps = std::max(1, int(0.5f * s.streamlineLengthMm / step));
  for (int b = 0; b < dims[v]; b += stride)
    for (int a = 0; a < dims[u]; a += stride) {
      const Eigen::Vector3i c = cellOn(axis, slice, a, b);
      const Eigen::Vector3f d = g.at(c.x(), c.y(), c.z());
      const float n = d.norm();
      if (!(n > 1e-6f)) continue;
      const Eigen::Vector3f centre = g.cellCenter(c.x(), c.y(), c.z());
      const Eigen::Vector3f dir = d / n;
      if (s.style == FieldStyle::Glyphs) {
        const Eigen::Vector3f half = 0.5f * s.glyphScale * float(stride) * g.voxelSize() * dir;
        const Eigen::Vector3f col = orientationColor(dir);
        pb.line({pb.add(centre - half, col), pb.add(centre + half, col)});
        continue;
      }
      // Streamline: backward half (reversed) then forward half.
      std::vector<Eigen::Vector3f> back, fwd;
      for (int sign : {-1, 1}) {
        std::vector<Eigen::Vector3f>& out = sign < 0 ? back : fwd;
        Eigen::Vector3f p = centre, ref = float(sign) * dir;
        for (int k = 0; k < halfSteps; ++k) {
          const Eigen::Vector3f d1 = fieldDirection(g, p, ref);
          if (d1.squaredNorm() == 0.f) break;
          const Eigen::Vector3f mid = p + 0.5f * step * d1;
          Eigen::Vector3f d2 = fieldDirection(g, mid, d1);   // midpoint (RK2) step
          if (d2.squaredNorm() == 0.f) d2 = d1;
          if (d2.dot(ref) < 0.2f) break;   // sharp turn: stop rather than zig-zag
          p += step * d2;
          ref = d2;
          out.push_back(p);
        }
      }
      std::vector<Eigen::Vector3f> line(back.rbegin(), back.rend());
      line.push_back(centre);
      line.insert(line.end(), fwd.begin(), fwd.end());
      if (line.size() < 2) continue;
      std::vector<vtkIdType> ids;
      for (std::size_t i = 0; i < line.size(); ++i) {
        const Eigen::Vector3f t = line[std::min(i + 1, line.size() - 1)] - line[i > 0 ? i - 1 : 0];
        ids.push_back(pb.add(line[i], orientationColor(t)));
      }
      pb.line(ids);
    }
  addOutline(pb, g, axis, slice);
  return pb.finish();
}

vtkSmartPointer<vtkPolyData> labelFieldPolyData(const LabelGrid& g, const FieldViewSettings& s) {
  PolyBuilder pb;
  if (g.size() == 0) return pb.finish();
  addSliceQuads(pb, g, s, [&g](const Eigen::Vector3i& c, Eigen::Vector3f& col) {
    const std::int32_t label = g.at(c.x(), c.y(), c.z());
    if (label < 0) return false;
    col = labelColor(label);
    return true;
  });
  return pb.finish();
}

vtkSmartPointer<vtkPolyData> scalarFieldPolyData(const ScalarGrid& g, const FieldViewSettings& s) {
  if (g.size() == 0) return vtkSmartPointer<vtkPolyData>::New();
  if (s.scalarSlice) {
    PolyBuilder pb;
    const float lo = *std::min_element(g.data().begin(), g.data().end());
    const float hi = *std::max_element(g.data().begin(), g.data().end());
    const float range = hi > lo ? hi - lo : 1.f;
    addSliceQuads(pb, g, s, [&](const Eigen::Vector3i& c, Eigen::Vector3f& col) {
      col = scalarRampColor((g.at(c.x(), c.y(), c.z()) - lo) / range);
      return true;
    });
    return pb.finish();
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.nx(), g.ny(), g.nz());
  image->SetOrigin(g.origin().x(), g.origin().y(), g.origin().z());
  image->SetSpacing(g.voxelSize(), g.voxelSize(), g.voxelSize());
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("value");
  values->SetNumberOfTuples(vtkIdType(g.size()));
  std::memcpy(values->GetPointer(0), g.data().data(), g.size() * sizeof(float));   // x fastest, as VTK
  image->GetPointData()->SetScalars(values);
  auto iso = vtkSmartPointer<vtkFlyingEdges3D>::New();
  iso->SetInputData(image);
  iso->SetValue(0, s.isoLevel);
  iso->ComputeNormalsOff();
  iso->ComputeScalarsOff();
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputConnection(iso->GetOutputPort());
  normals->SetFeatureAngle(60.0);
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(normals->GetOutput());
  return out;
}

}  // namespace hairdig
