#include "algorithms/common/MeshDistance.h"

#include <Eigen/Geometry>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <limits>
#include <optional>
#include <vector>

namespace hairdig {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, K>;
using Tree = Side::AABB_tree;

// Distances and rays run on a triangle-soup tree with the plain double kernel (no filtered
// predicates needed there, several times faster); inside() needs the robust kernel.
using SK = CGAL::Simple_cartesian<double>;
using SPoint = SK::Point_3;
using STriangle = SK::Triangle_3;
using SoupIt = std::vector<STriangle>::const_iterator;
using SoupPrimitive = CGAL::AABB_triangle_primitive<SK, SoupIt>;
using SoupTree = CGAL::AABB_tree<CGAL::AABB_traits<SK, SoupPrimitive>>;

Point toCgal(const Eigen::Vector3f& p) { return Point(p.x(), p.y(), p.z()); }
SPoint toSimple(const Eigen::Vector3f& p) { return SPoint(p.x(), p.y(), p.z()); }
Eigen::Vector3f toEigen(const SPoint& p) { return Eigen::Vector3f(float(p.x()), float(p.y()), float(p.z())); }
}  // namespace

struct MeshDistance::Impl {
  Mesh mesh;
  std::vector<Eigen::Vector3f> faceNormals;
  std::unique_ptr<Tree> tree;
  std::optional<Side> side;
  std::vector<STriangle> soup;
  std::unique_ptr<SoupTree> soupTree;
  int faceOf(SoupIt it) const { return int(it - soup.begin()); }
};

MeshDistance::MeshDistance(const TriangleMesh& input) : impl_(std::make_unique<Impl>()) {
  input.checkInvariants();
  Mesh& m = impl_->mesh;
  std::vector<Mesh::Vertex_index> vids;
  vids.reserve(input.vertices.size());
  for (const auto& v : input.vertices) vids.push_back(m.add_vertex(toCgal(v)));
  impl_->faceNormals.reserve(input.faces.size());
  for (const auto& f : input.faces) {
    // Surface_mesh face indices follow insertion order, so face i of the input is face i here.
    Mesh::Face_index fi = m.add_face(vids[f[0]], vids[f[1]], vids[f[2]]);
    if (fi == Mesh::null_face()) {
      // Non-manifold or degenerate connectivity: keep the triangle as an isolated face.
      const auto a = m.add_vertex(toCgal(input.vertices[f[0]]));
      const auto b = m.add_vertex(toCgal(input.vertices[f[1]]));
      const auto c = m.add_vertex(toCgal(input.vertices[f[2]]));
      m.add_face(a, b, c);
    }
    const Eigen::Vector3f n = (input.vertices[f[1]] - input.vertices[f[0]])
                                  .cross(input.vertices[f[2]] - input.vertices[f[0]]);
    const float len = n.norm();
    impl_->faceNormals.push_back(len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitY());
  }
  if (m.number_of_faces() == 0) return;
  impl_->tree = std::make_unique<Tree>(faces(m).first, faces(m).second, m);
  impl_->tree->build();
  impl_->soup.reserve(input.faces.size());
  for (const auto& f : input.faces)
    impl_->soup.emplace_back(toSimple(input.vertices[f[0]]), toSimple(input.vertices[f[1]]),
                             toSimple(input.vertices[f[2]]));
  impl_->soupTree = std::make_unique<SoupTree>(impl_->soup.begin(), impl_->soup.end());
  impl_->soupTree->build();
  impl_->soupTree->accelerate_distance_queries();
  // Side_of_triangle_mesh on the already built tree never builds anything lazily.
  impl_->side.emplace(*impl_->tree);
}

MeshDistance::~MeshDistance() = default;
MeshDistance::MeshDistance(MeshDistance&&) noexcept = default;
MeshDistance& MeshDistance::operator=(MeshDistance&&) noexcept = default;

bool MeshDistance::empty() const { return !impl_ || !impl_->tree; }

float MeshDistance::unsignedDistance(const Eigen::Vector3f& p) const {
  if (empty()) return std::numeric_limits<float>::infinity();
  return float(std::sqrt(impl_->soupTree->squared_distance(toSimple(p))));
}

Eigen::Vector3f MeshDistance::closestPoint(const Eigen::Vector3f& p, Eigen::Vector3f* faceNormal,
                                           int* face) const {
  if (empty()) {
    if (faceNormal) *faceNormal = Eigen::Vector3f::UnitY();
    if (face) *face = -1;
    return p;
  }
  const auto hit = impl_->soupTree->closest_point_and_primitive(toSimple(p));
  const int f = impl_->faceOf(hit.second);
  if (faceNormal) *faceNormal = impl_->faceNormals[f];
  if (face) *face = f;
  return toEigen(hit.first);
}

bool MeshDistance::inside(const Eigen::Vector3f& p) const {
  if (empty()) return false;
  return (*impl_->side)(toCgal(p)) == CGAL::ON_BOUNDED_SIDE;
}

float MeshDistance::signedDistance(const Eigen::Vector3f& p) const {
  const float d = unsignedDistance(p);
  return inside(p) ? -d : d;
}

bool MeshDistance::intersectRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float& t,
                                int* face) const {
  if (empty() || dir.squaredNorm() == 0.f) return false;
  const SK::Ray_3 ray(toSimple(origin), SK::Vector_3(dir.x(), dir.y(), dir.z()));
  const auto hit = impl_->soupTree->first_intersection(ray);
  if (!hit) return false;
  const SPoint o = toSimple(origin);
  double best = std::numeric_limits<double>::infinity();
  if (const SPoint* q = boost::get<SPoint>(&hit->first)) {
    best = std::sqrt(CGAL::squared_distance(o, *q));
  } else if (const SK::Segment_3* s = boost::get<SK::Segment_3>(&hit->first)) {
    best = std::sqrt(std::min(CGAL::squared_distance(o, s->source()), CGAL::squared_distance(o, s->target())));
  } else {
    return false;
  }
  t = float(best / double(dir.norm()));
  if (face) *face = impl_->faceOf(hit->second);
  return true;
}

}  // namespace hairdig
