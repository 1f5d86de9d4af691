#pragma once
// Internal to api/ (not installed): pieces the jobs' reports share.
#include "spectrad/api/job.h"
#include "spectrad/optics/fresnel.h"

namespace spectrad::api {

/// [x, y, z]; a negative zero prints as 0 (a flipped normal's -0).
inline Report vec_json(const Vec3& v) { return Report::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }

/// R_s, R_p, R, T of a Fresnel result (in that order).
inline void add_fresnel_json(Report& j, const FresnelResult& f) {
  j["R_s"] = f.Rs;
  j["R_p"] = f.Rp;
  j["R"] = f.R;
  j["T"] = f.T;
}

}  // namespace spectrad::api
