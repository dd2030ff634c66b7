// All of silmocap's rtc* calls, in the shape of Embree's tutorials/minimal: device with an error
// callback, scene, one user geometry with bounds / intersect / occluded callbacks, commit, query.
#include "synth/embree_scene.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

namespace silmocap {

void CylinderShape::Bounds(glm::dvec3* lo, glm::dvec3* hi) const {
  // An end ellipse c + ru cos(a) u + rv sin(a) v spans +-sqrt((ru u_k)^2 + (rv v_k)^2) about c
  // along coordinate k; the cylinder is the convex hull of its two end ellipses.
  glm::dvec3 ext;
  for (int k = 0; k < 3; ++k) {
    ext[k] = std::sqrt(u_radius_m * u_radius_m * u_axis[k] * u_axis[k] +
                       v_radius_m * v_radius_m * v_axis[k] * v_axis[k]);
  }
  const glm::dvec3 a = base;
  const glm::dvec3 b = tip();
  *lo = glm::min(a, b) - ext;
  *hi = glm::max(a, b) + ext;
}

std::array<CylinderShape, kNumSegments> BodyCylinders(const SkeletonPose& pose,
                                                      const BodyDimensions& body) {
  const auto joints = ForwardKinematics(pose, body);
  std::array<CylinderShape, kNumSegments> shapes;
  for (int i = 0; i < kNumSegments; ++i) {
    const Segment s = SegmentAt(i);
    CylinderShape& c = shapes[i];
    c.base = joints[Index(ProximalJoint(s))];
    const glm::dvec3 tip = joints[Index(DistalJoint(s))];
    c.length_m = glm::length(tip - c.base);
    c.axis = c.length_m > 0.0 ? (tip - c.base) / c.length_m : glm::dvec3(0, 1, 0);
    const double r = 0.5 * body.diameter(s);
    glm::dvec3 ref;
    if (s == Segment::kTorso) {
      ref = pose.torso_left;
    } else {
      // Round segments: any perpendicular basis; pick the coordinate axis least parallel to the
      // segment so the basis is well conditioned.
      const glm::dvec3 aa = glm::abs(c.axis);
      ref = (aa.x <= aa.y && aa.x <= aa.z) ? glm::dvec3(1, 0, 0)
            : (aa.y <= aa.z)               ? glm::dvec3(0, 1, 0)
                                           : glm::dvec3(0, 0, 1);
    }
    glm::dvec3 u = ref - glm::dot(ref, c.axis) * c.axis;
    if (glm::length(u) < 1e-9) u = glm::dvec3(c.axis.y, -c.axis.x, 0.0);  // degenerate input
    c.u_axis = glm::normalize(u);
    // v = cross(left, torso_dir): for the torso the front-back (depth) axis, pointing forward
    // like forward = cross(torso_left, up) in synth/camera_rig.h.
    c.v_axis = glm::normalize(glm::cross(c.u_axis, c.axis));
    c.u_radius_m = r;
    c.v_radius_m = s == Segment::kTorso ? r * body.torso_depth_ratio : r;
  }
  return shapes;
}

bool IntersectCylinder(const CylinderShape& c,
                       const glm::dvec3& origin,
                       const glm::dvec3& direction,
                       double t_min,
                       double t_max,
                       double* t,
                       glm::dvec3* normal) {
  // In the cylinder's scaled local frame the cross-section is the unit circle, and the map is
  // affine, so the ray parameter t is the same in both frames.
  const glm::dvec3 p = origin - c.base;
  const double ox = glm::dot(p, c.u_axis) / c.u_radius_m;
  const double oy = glm::dot(p, c.v_axis) / c.v_radius_m;
  const double oz = glm::dot(p, c.axis);
  const double dx = glm::dot(direction, c.u_axis) / c.u_radius_m;
  const double dy = glm::dot(direction, c.v_axis) / c.v_radius_m;
  const double dz = glm::dot(direction, c.axis);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Interval inside the infinite elliptic cylinder.
  double side_in = -kInf, side_out = kInf;
  const double a = dx * dx + dy * dy;
  const double cc = ox * ox + oy * oy - 1.0;
  if (a > 1e-18) {
    const double b = ox * dx + oy * dy;  // half of the usual B
    const double disc = b * b - a * cc;
    if (disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    side_in = (-b - sq) / a;
    side_out = (-b + sq) / a;
  } else if (cc > 0.0) {
    return false;  // parallel to the axis and outside
  }
  // Interval between the two cap planes.
  double cap_in = -kInf, cap_out = kInf;
  if (std::abs(dz) > 1e-18) {
    const double t0 = -oz / dz;
    const double t1 = (c.length_m - oz) / dz;
    cap_in = std::min(t0, t1);
    cap_out = std::max(t0, t1);
  } else if (oz < 0.0 || oz > c.length_m) {
    return false;
  }
  const double t_in = std::max(side_in, cap_in);
  const double t_out = std::min(side_out, cap_out);
  if (t_in > t_out || t_in <= t_min || t_in >= t_max) return false;
  *t = t_in;
  if (side_in >= cap_in) {
    const double x = ox + t_in * dx;
    const double y = oy + t_in * dy;
    // Normal of x^2 + y^2 = 1 mapped back by the inverse transpose of the scaling.
    *normal = glm::normalize((x / c.u_radius_m) * c.u_axis + (y / c.v_radius_m) * c.v_axis);
  } else {
    *normal = dz > 0.0 ? -c.axis : c.axis;  // entering through the proximal or distal cap
  }
  return true;
}

namespace {

// Collects the first Embree device error; the device callback may run on any thread.
struct ErrorSink {
  std::mutex mutex;
  std::string error;
};

}  // namespace

struct EmbreeScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::array<CylinderShape, kNumSegments> shapes{};
  ErrorSink errors;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  Status TakeError(const char* what) {
    std::lock_guard<std::mutex> lock(errors.mutex);
    if (errors.error.empty()) return Status::Ok();
    Status s = Internal("Embree {}: {}", what, errors.error);
    errors.error.clear();
    return s;
  }
};

namespace {

void ErrorCallback(void* user_ptr, RTCError code, const char* str) {
  auto* sink = static_cast<ErrorSink*>(user_ptr);
  std::lock_guard<std::mutex> lock(sink->mutex);
  if (sink->error.empty()) {
    sink->error = "error " + std::to_string(static_cast<int>(code)) + ": " + (str ? str : "");
  }
}

void BoundsCallback(const RTCBoundsFunctionArguments* args) {
  const auto* shapes = static_cast<const CylinderShape*>(args->geometryUserPtr);
  glm::dvec3 lo, hi;
  shapes[args->primID].Bounds(&lo, &hi);
  // Widen by a float ulp-scale margin so float rounding never clips the analytic surface.
  constexpr double kPad = 1e-5;
  args->bounds_o->lower_x = static_cast<float>(lo.x - kPad);
  args->bounds_o->lower_y = static_cast<float>(lo.y - kPad);
  args->bounds_o->lower_z = static_cast<float>(lo.z - kPad);
  args->bounds_o->upper_x = static_cast<float>(hi.x + kPad);
  args->bounds_o->upper_y = static_cast<float>(hi.y + kPad);
  args->bounds_o->upper_z = static_cast<float>(hi.z + kPad);
}

// Lane i of an N-wide ray against primitive `prim`: the analytic intersection within the lane's
// [tnear, tfar] (shared by the intersect and occluded callbacks).
bool LaneHit(const CylinderShape& shape,
             RTCRayN* ray,
             unsigned n,
             unsigned i,
             double* t,
             glm::dvec3* normal) {
  const glm::dvec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
  const glm::dvec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
  return IntersectCylinder(
      shape, o, d, RTCRayN_tnear(ray, n, i), RTCRayN_tfar(ray, n, i), t, normal);
}

// Called with N = 1 (rtcIntersect1 / rtcOccluded1) or N = 8 (rtcIntersect8 packets); each valid
// lane is tested on its own with the analytic intersection.
void IntersectCallback(const RTCIntersectFunctionNArguments* args) {
  const auto* shapes = static_cast<const CylinderShape*>(args->geometryUserPtr);
  const unsigned n = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    double t = 0.0;
    glm::dvec3 nrm;
    if (!LaneHit(shapes[args->primID], ray, n, i, &t, &nrm)) continue;
    RTCRayN_tfar(ray, n, i) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, n, i) = static_cast<float>(nrm.x);
    RTCHitN_Ng_y(hit, n, i) = static_cast<float>(nrm.y);
    RTCHitN_Ng_z(hit, n, i) = static_cast<float>(nrm.z);
    RTCHitN_u(hit, n, i) = 0.0f;
    RTCHitN_v(hit, n, i) = 0.0f;
    RTCHitN_primID(hit, n, i) = args->primID;
    RTCHitN_geomID(hit, n, i) = args->geomID;
    RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
  }
}

void OccludedCallback(const RTCOccludedFunctionNArguments* args) {
  const auto* shapes = static_cast<const CylinderShape*>(args->geometryUserPtr);
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    double t = 0.0;
    glm::dvec3 nrm;
    if (LaneHit(shapes[args->primID], args->ray, n, i, &t, &nrm)) {
      RTCRayN_tfar(args->ray, n, i) = -std::numeric_limits<float>::infinity();  // "occluded"
    }
  }
}

}  // namespace

EmbreeScene::EmbreeScene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EmbreeScene::~EmbreeScene() = default;

StatusOr<std::unique_ptr<EmbreeScene>> EmbreeScene::Create() {
  auto impl = std::make_unique<Impl>();
  impl->device = rtcNewDevice(nullptr);
  if (!impl->device) {
    return Internal("Embree rtcNewDevice failed: error {}",
                    static_cast<int>(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(impl->device, ErrorCallback, &impl->errors);
  SILMOCAP_RETURN_IF_ERROR(impl->TakeError("device"));
  return std::unique_ptr<EmbreeScene>(new EmbreeScene(std::move(impl)));
}

Status EmbreeScene::Build(const std::array<CylinderShape, kNumSegments>& shapes) {
  for (int i = 0; i < kNumSegments; ++i) {
    const CylinderShape& c = shapes[i];
    if (!(c.length_m > 0.0) || !(c.u_radius_m > 0.0) || !(c.v_radius_m > 0.0) ||
        !std::isfinite(c.base.x + c.base.y + c.base.z)) {
      return InvalidArgument(
          "scene segment {}: length {} m, radii {} m / {} m: must be finite and > 0",
          SegmentName(SegmentAt(i)),
          c.length_m,
          c.u_radius_m,
          c.v_radius_m);
    }
  }
  impl_->shapes = shapes;
  if (impl_->scene) {
    rtcReleaseScene(impl_->scene);
    impl_->scene = nullptr;
  }
  RTCScene scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_LOW);  // 10 primitives: build speed wins
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, kNumSegments);
  rtcSetGeometryUserData(geom, impl_->shapes.data());
  rtcSetGeometryBoundsFunction(geom, BoundsCallback, nullptr);
  rtcSetGeometryIntersectFunction(geom, IntersectCallback);
  rtcSetGeometryOccludedFunction(geom, OccludedCallback);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  impl_->scene = scene;
  return impl_->TakeError("scene build");
}

SceneHit EmbreeScene::Intersect(const glm::dvec3& origin,
                                const glm::dvec3& direction,
                                double t_max) const {
  SceneHit out;
  if (!impl_->scene) return out;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(direction.x);
  rh.ray.dir_y = static_cast<float>(direction.y);
  rh.ray.dir_z = static_cast<float>(direction.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(std::min(t_max, 1e30));
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.segment = static_cast<int>(rh.hit.primID);
  out.t = rh.ray.tfar;
  out.normal = glm::dvec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  return out;
}

void EmbreeScene::Intersect8(const glm::dvec3* origins,
                             const glm::dvec3* directions,
                             int count,
                             SceneHit* hits) const {
  for (int i = 0; i < count; ++i) hits[i] = SceneHit();
  if (!impl_->scene || count <= 0) return;
  alignas(32) int valid[8];
  alignas(32) RTCRayHit8 rh;
  for (int i = 0; i < 8; ++i) {
    const int k = i < count ? i : 0;
    valid[i] = i < count ? -1 : 0;
    rh.ray.org_x[i] = static_cast<float>(origins[k].x);
    rh.ray.org_y[i] = static_cast<float>(origins[k].y);
    rh.ray.org_z[i] = static_cast<float>(origins[k].z);
    rh.ray.dir_x[i] = static_cast<float>(directions[k].x);
    rh.ray.dir_y[i] = static_cast<float>(directions[k].y);
    rh.ray.dir_z[i] = static_cast<float>(directions[k].z);
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = 1e30f;
    rh.ray.time[i] = 0.0f;
    rh.ray.mask[i] = 0xFFFFFFFFu;
    rh.ray.id[i] = 0;
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect8(valid, impl_->scene, &context, &rh);
  for (int i = 0; i < count; ++i) {
    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
    hits[i].segment = static_cast<int>(rh.hit.primID[i]);
    hits[i].t = rh.ray.tfar[i];
    hits[i].normal = glm::dvec3(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
  }
}

bool EmbreeScene::Occluded(const glm::dvec3& origin,
                           const glm::dvec3& direction,
                           double t_min,
                           double t_max) const {
  if (!impl_->scene) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.dir_x = static_cast<float>(direction.x);
  ray.dir_y = static_cast<float>(direction.y);
  ray.dir_z = static_cast<float>(direction.z);
  ray.tnear = static_cast<float>(t_min);
  ray.tfar = static_cast<float>(std::min(t_max, 1e30));
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace silmocap
