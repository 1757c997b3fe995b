#include "meshes/embree_queries.hpp"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <set>

#include "meshes/error.hpp"

namespace meshes {

namespace {

RTCDevice shared_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (!d) throw Error("Embree could not create a device");
    return d;
  }();
  return device;
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

}  // namespace

struct SurfaceQueries::Scene {
  RTCScene handle = nullptr;
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  double extent = 1.0;
};

SurfaceQueries::SurfaceQueries(const PanelMesh& stored) : scene_(std::make_unique<Scene>()) {
  const PanelMesh mesh = stored.symmetry.any() ? stored.expanded() : stored;
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    mesh.for_each_triangle(i, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
      scene_->triangles.push_back({a, b, c});
    });
  }
  const auto [lo, hi] = mesh.bounds();
  scene_->extent = std::max(1.0, (hi - lo).norm());
  RTCDevice device = shared_device();
  scene_->handle = rtcNewScene(device);
  rtcSetSceneFlags(scene_->handle, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  const auto count = scene_->triangles.size();
  auto* vertex = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * count));
  auto* index = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), count));
  for (std::size_t t = 0; t < count; ++t) {
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) vertex[9 * t + 3 * c + k] = static_cast<float>(scene_->triangles[t][c][k]);
      index[3 * t + c] = static_cast<unsigned>(3 * t + c);
    }
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_->handle, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_->handle);
}

SurfaceQueries::~SurfaceQueries() {
  if (scene_ && scene_->handle) rtcReleaseScene(scene_->handle);
}

namespace {

RTCRayHit make_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near, double t_far) {
  RTCRayHit r{};
  r.ray.org_x = float(origin.x());
  r.ray.org_y = float(origin.y());
  r.ray.org_z = float(origin.z());
  r.ray.dir_x = float(direction.x());
  r.ray.dir_y = float(direction.y());
  r.ray.dir_z = float(direction.z());
  r.ray.tnear = float(t_near);
  r.ray.tfar = float(t_far);
  r.ray.mask = 0xFFFFFFFF;
  r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return r;
}

}  // namespace

bool SurfaceQueries::segment_hits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const double length = (b - a).norm();
  if (length == 0.0) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  auto r = make_ray(a, (b - a) / length, 0.0, length);
  rtcIntersect1(scene_->handle, &context, &r);
  return r.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

bool SurfaceQueries::contains(const Eigen::Vector3d& point) const {
  // Cast downwards (never through the waterplane) and count crossings; a slight tilt avoids
  // running exactly along vertical edges.
  const Eigen::Vector3d direction = Eigen::Vector3d(1.3e-3, 0.7e-3, -1.0).normalized();
  const double step = 1e-6 * scene_->extent;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  int crossings = 0;
  double t_near = 0.0;
  for (int guard = 0; guard < 100000; ++guard) {
    auto r = make_ray(point, direction, t_near, std::numeric_limits<float>::infinity());
    rtcIntersect1(scene_->handle, &context, &r);
    if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
    ++crossings;
    t_near = r.ray.tfar + step;
  }
  return crossings % 2 == 1;
}

namespace {

struct DistanceQuery {
  const std::vector<std::array<Eigen::Vector3d, 3>>* triangles;
  Eigen::Vector3d point;
  double best;
};

bool distance_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<DistanceQuery*>(args->userPtr);
  const auto& t = (*q->triangles)[args->primID];
  const double d = (closest_on_triangle(q->point, t[0], t[1], t[2]) - q->point).norm();
  if (d < q->best) {
    q->best = d;
    args->query->radius = static_cast<float>(d);
    return true;
  }
  return false;
}

}  // namespace

double SurfaceQueries::distance(const Eigen::Vector3d& point, double limit) const {
  DistanceQuery data{&scene_->triangles, point, limit};
  RTCPointQuery query;
  query.x = float(point.x());
  query.y = float(point.y());
  query.z = float(point.z());
  query.radius = float(limit);
  query.time = 0.0f;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene_->handle, &query, &context, distance_callback, &data);
  return data.best;
}

std::vector<Clearance> component_clearances(const PanelMesh& whole, double limit) {
  const int n = whole.component_count();
  std::vector<PanelMesh> parts;
  std::vector<std::unique_ptr<SurfaceQueries>> scenes;
  for (int c = 0; c < n; ++c) {
    parts.push_back(whole.component(c));
    scenes.push_back(std::make_unique<SurfaceQueries>(parts.back()));
  }
  auto edges_of = [](const PanelMesh& m) {
    std::set<std::pair<int, int>> edges;
    for (const auto& p : m.panels) {
      for (int k = 0; k < p.vertex_count(); ++k) {
        const int a = p.vertex[k], b = p.vertex[(k + 1) % p.vertex_count()];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
    }
    return edges;
  };
  std::vector<Clearance> result;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      Clearance gap{a, b, limit, Eigen::Vector3d::Zero()};
      for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
        const auto& mesh = parts[from];
        const auto& other = *scenes[to];
        auto intersect = [&](const Eigen::Vector3d& at) {
          throw GeometryError(fmt::format("components '{}' and '{}' intersect (near ({:.3f}, {:.3f}, {:.3f}))",
                                          whole.component_names[a], whole.component_names[b], at.x(), at.y(), at.z()));
        };
        for (auto [i, j] : edges_of(mesh)) {
          if (other.segment_hits(mesh.vertices[i], mesh.vertices[j])) intersect(mesh.vertices[i]);
        }
        const auto probe = mesh.geometry(0).centroid;
        if (other.contains(probe)) intersect(probe);
        for (const auto& v : mesh.vertices) {
          const double d = other.distance(v, gap.gap);
          if (d < gap.gap) gap = {a, b, d, v};
        }
      }
      result.push_back(gap);
    }
  }
  return result;
}

}  // namespace meshes
