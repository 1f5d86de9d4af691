#include "spectrad/api/optics_jobs.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "spectrad/api/detail/report_util.h"
#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/metals.h"
#include "spectrad/optics/optics.h"

namespace spectrad::api {
namespace {

constexpr const char* kReflect = "optics reflect";
constexpr const char* kRefract = "optics refract";
constexpr const char* kFresnel = "optics fresnel";

// The conventions of the vector jobs, echoed in their reports.
constexpr const char* kDirectionConvention =
    "direction d: the way the light travels, towards the surface; reflected and refracted: the "
    "ways it travels afterwards. The normal is turned to face the incoming light (d . n < 0) if "
    "given the other way (normal_flipped).";
constexpr const char* kViewConvention =
    "view V: from the surface towards the viewer; reflected R = 2 (N . V) N - V points away "
    "from the surface (the lecture's form; the mirror direction of V).";

ParamSpec index_param(const char* name, const char* help, bool required) {
  ParamSpec p = param(name, Kind::Number, "1", help);
  p.range = Range::positive();
  p.required = required;
  return p;
}

ParamSpec direction_param(const char* name, const char* help) { return param(name, Kind::Direction, "1", help); }

ParamSpec normal_param(const char* help) {
  ParamSpec p = direction_param("normal", help);
  p.default_value = std::vector<double>{0.0, 0.0, 1.0};
  return p;
}

ParamSpec angle_param(bool required) {
  ParamSpec p = param("angle_deg", Kind::Number, "deg", "angle of incidence from the normal");
  p.range = Range::closed(0.0, 90.0);
  p.required = required;
  return p;
}

const std::vector<ParamSpec>& reflect_params() {
  static const std::vector<ParamSpec> p = {
      direction_param("direction", "x,y,z: the way the light travels, towards the surface (any length)"),
      direction_param("view", "x,y,z: from the surface towards the viewer (the lecture's V; any length)"),
      normal_param("x,y,z: the surface normal (turned to face the light or the viewer)"),
      index_param("ior_in", "index of the medium the light comes from (with ior_out: Fresnel R and T)", false),
      index_param("ior_out", "index of the medium beyond the surface", false),
  };
  return p;
}

const std::vector<ParamSpec>& refract_params() {
  static const std::vector<ParamSpec> p = {
      index_param("ior_in", "index of the medium the light comes from", true),
      index_param("ior_out", "index of the medium it enters", true),
      direction_param("direction", "x,y,z: the way the light travels, towards the surface (any length)"),
      normal_param("x,y,z: the surface normal (turned to face the light)"),
      [] {
        ParamSpec a = angle_param(false);
        a.help += ", instead of direction (plane of incidence x-z, normal +z)";
        return a;
      }(),
  };
  return p;
}

const std::vector<ParamSpec>& fresnel_params() {
  static const std::vector<ParamSpec> p = {
      [] {
        ParamSpec a = param("ior", Kind::Numbers, "1", "n (dielectric) or n,k (conductor) of the far side");
        a.range = Range::non_negative();
        return a;
      }(),
      [] {
        ParamSpec a = param("material", Kind::Choice, "", "a catalogue metal (Rakic 1998) or glass (Sellmeier)");
        for (const auto& m : metal_catalogue()) a.choices.push_back(m.name);
        for (const auto& g : glass_catalogue()) a.choices.push_back(g.name);
        a.choices.push_back("BK7");  // optics/dispersion.h: N-BK7's short name
        return a;
      }(),
      [] {
        ParamSpec a = param("wavelength_nm", Kind::Number, "nm", "vacuum wavelength, for material");
        a.range = Range::positive();
        a.default_value = 587.5618;
        return a;
      }(),
      angle_param(true),
      [] {
        ParamSpec a = index_param("outside_ior", "index of the incident medium", false);
        a.default_value = 1.0;
        return a;
      }(),
  };
  return p;
}

// "both or neither" of two optional indices.
void check_pair(const std::vector<ParamSpec>& params, const char* job, const std::optional<double>& a,
                const std::optional<double>& b) {
  if (a.has_value() != b.has_value())
    throw InputError({job, 0, a ? "ior_out" : "ior_in"}, "give both ior_in and ior_out, or neither");
  if (a) {
    check_number(find_param(params, "ior_in"), *a, job);
    check_number(find_param(params, "ior_out"), *b, job);
  }
}

double angle_between_deg(double cos_angle) { return std::acos(std::clamp(cos_angle, 0.0, 1.0)) / constants::kDegree; }

}  // namespace

ReflectReport reflect_vector(const ReflectRequest& q) {
  const auto& P = reflect_params();
  if (q.direction.has_value() == q.view.has_value())
    throw InputError({kReflect, 0, "direction"},
                     "give exactly one of `direction` (travel) and `view` (towards the viewer)");
  check_pair(P, kReflect, q.ior_in, q.ior_out);
  ReflectReport r;
  r.normal = check_direction(find_param(P, "normal"), q.normal, kReflect);
  double cos_i = 0.0;
  if (q.direction) {
    const Vec3 d = check_direction(find_param(P, "direction"), *q.direction, kReflect);
    if (d.dot(r.normal) > 0.0) {
      r.normal = -r.normal;
      r.normal_flipped = true;
    }
    cos_i = -d.dot(r.normal);
    r.reflected = d - 2.0 * d.dot(r.normal) * r.normal;  // r = d - 2 (d . n) n
    r.direction = d;
  } else {
    const Vec3 v = check_direction(find_param(P, "view"), *q.view, kReflect);
    if (v.dot(r.normal) < 0.0) {
      r.normal = -r.normal;
      r.normal_flipped = true;
    }
    cos_i = v.dot(r.normal);
    r.reflected = 2.0 * r.normal.dot(v) * r.normal - v;  // R = 2 (N . V) N - V
    r.view = v;
  }
  r.reflected.normalize();
  r.angle_deg = angle_between_deg(cos_i);
  if (q.ior_in) {
    r.fresnel = fresnel_dielectric(std::clamp(cos_i, 0.0, 1.0), *q.ior_in, *q.ior_out);
    r.ior_in = q.ior_in;
    r.ior_out = q.ior_out;
  }
  return r;
}

Report to_json(const ReflectReport& r) {
  Report j;
  if (r.direction) {
    j["direction"] = vec_json(*r.direction);
    j["convention"] = kDirectionConvention;
  } else {
    j["view"] = vec_json(*r.view);
    j["convention"] = kViewConvention;
  }
  j["normal"] = vec_json(r.normal);
  j["normal_flipped"] = r.normal_flipped;
  j["reflected"] = vec_json(r.reflected);
  j["angle_of_incidence_deg"] = r.angle_deg;
  j["angle_of_reflection_deg"] = r.angle_deg;
  if (r.fresnel) {
    add_fresnel_json(j, *r.fresnel);
    j["ior_in"] = *r.ior_in;
    j["ior_out"] = *r.ior_out;
  }
  return j;
}

RefractReport refract_vector(const RefractRequest& q) {
  const auto& P = refract_params();
  check_number(find_param(P, "ior_in"), q.ior_in, kRefract);
  check_number(find_param(P, "ior_out"), q.ior_out, kRefract);
  if (q.direction.has_value() == q.angle_deg.has_value())
    throw InputError({kRefract, 0, "direction"}, "give exactly one of `direction` (with `normal`) and `angle_deg`");
  RefractReport r;
  if (q.direction) {
    r.normal = check_direction(find_param(P, "normal"), q.normal, kRefract);
    r.direction = check_direction(find_param(P, "direction"), *q.direction, kRefract);
    if (r.direction.dot(r.normal) > 0.0) {
      r.normal = -r.normal;
      r.normal_flipped = true;
    }
  } else {
    const double theta = check_number(find_param(P, "angle_deg"), *q.angle_deg, kRefract) * constants::kDegree;
    r.direction = Vec3(std::sin(theta), 0.0, -std::cos(theta));
    r.normal = Vec3(0.0, 0.0, 1.0);
  }
  const Vec3& d = r.direction;
  const double cos_i = std::clamp(-d.dot(r.normal), 0.0, 1.0);
  const Refraction t = refract(-d, r.normal, q.ior_in, q.ior_out);
  r.tir = t.total_internal_reflection;
  r.reflected = (d - 2.0 * d.dot(r.normal) * r.normal).normalized();
  if (!r.tir) {
    r.refracted = t.direction;
    r.angle_out_deg = angle_between_deg(t.cos_t);
  }
  r.angle_in_deg = angle_between_deg(cos_i);
  if (auto c = critical_angle(q.ior_in, q.ior_out)) r.critical_angle_deg = *c / constants::kDegree;
  r.brewster_angle_deg = brewster_angle(q.ior_in, q.ior_out) / constants::kDegree;
  r.ior_in = q.ior_in;
  r.ior_out = q.ior_out;
  r.fresnel = fresnel_dielectric(cos_i, q.ior_in, q.ior_out);
  return r;
}

Report to_json(const RefractReport& r) {
  Report j;
  j["tir"] = r.tir;
  j["direction"] = vec_json(r.direction);
  j["normal"] = vec_json(r.normal);
  j["normal_flipped"] = r.normal_flipped;
  j["reflected"] = vec_json(r.reflected);
  j["refracted"] = r.refracted ? vec_json(*r.refracted) : Report(nullptr);
  j["angle_in_deg"] = r.angle_in_deg;
  if (r.angle_out_deg) j["angle_out_deg"] = *r.angle_out_deg;
  if (r.critical_angle_deg) j["critical_angle_deg"] = *r.critical_angle_deg;
  j["brewster_angle_deg"] = r.brewster_angle_deg;
  j["ior_in"] = r.ior_in;
  j["ior_out"] = r.ior_out;
  add_fresnel_json(j, r.fresnel);
  j["convention"] = kDirectionConvention;
  return j;
}

FresnelReport fresnel_at(const FresnelRequest& q) {
  const auto& P = fresnel_params();
  if (q.ior.has_value() == q.material.has_value())
    throw InputError({kFresnel, 0, "ior"}, "give exactly one of `ior` and `material`");
  FresnelReport r;
  r.angle_deg = check_number(find_param(P, "angle_deg"), q.angle_deg, kFresnel);
  r.outside_ior = check_number(find_param(P, "outside_ior"), q.outside_ior, kFresnel);
  std::complex<double> eta;
  if (q.material) {
    const ParamSpec& m = find_param(P, "material");
    check_choice(m, *q.material, kFresnel);
    const double nm = check_number(find_param(P, "wavelength_nm"), q.wavelength_nm, kFresnel);
    try {
      eta = is_metal(*q.material) ? metal(*q.material).index(nm) : glass(*q.material).index(nm);
    } catch (const InputError& e) {  // outside the model's range: named as this job's field
      throw InputError({kFresnel, 0, "wavelength_nm"}, e.reason());
    }
    r.material = *q.material;
    r.wavelength_nm = nm;
  } else {
    const ParamSpec& s = find_param(P, "ior");
    check_numbers(s, *q.ior, kFresnel);
    if (q.ior->empty() || q.ior->size() > 2) throw InputError({kFresnel, 0, "ior"}, "give n or n,k");
    eta = {(*q.ior)[0], q.ior->size() == 2 ? (*q.ior)[1] : 0.0};
    if (!(eta.real() > 0.0)) throw InputError({kFresnel, 0, "ior"}, "need n > 0 and k >= 0");
  }
  const double c = std::cos(r.angle_deg * constants::kDegree);
  const bool conductor = eta.imag() > 0.0;
  r.fresnel = conductor ? fresnel_conductor(c, r.outside_ior, eta) : fresnel_dielectric(c, r.outside_ior, eta.real());
  if (!conductor) r.schlick = fresnel_schlick(c, r.outside_ior, eta.real());
  r.n = eta.real();
  r.k = eta.imag();
  return r;
}

Report to_json(const FresnelReport& r) {
  Report j;
  add_fresnel_json(j, r.fresnel);
  j["tir"] = r.fresnel.total_internal_reflection;
  if (r.schlick) j["R_schlick"] = *r.schlick;
  j["ior"] = {r.n, r.k};
  j["outside_ior"] = r.outside_ior;
  j["angle_deg"] = r.angle_deg;
  if (r.material) {
    j["material"] = *r.material;
    j["wavelength_nm"] = *r.wavelength_nm;
  }
  j["T_meaning"] = r.k > 0.0 ? "absorbed by the conductor (1 - R)" : "transmitted (1 - R)";
  return j;
}

using Numbers = std::vector<double>;

Job make_optics_reflect_job() {
  return {
      kReflect,
      "The mirror direction: r = d - 2 (d . n) n, or R = 2 (N . V) N - V",
      reflect_params(),
      [](const Bound& b) {
        return to_json(reflect_vector({b.vector3("direction"), b.vector3("view"), *b.vector3("normal"),
                                       b.number("ior_in"), b.number("ior_out")}));
      },
      {{{"view", Numbers{0.0, 1.0, 1.0}}},
       {{"direction", Numbers{1.0, 0.0, -1.0}}, {"ior_in", 1.0}, {"ior_out", 1.5}},
       {{"direction", Numbers{0.3, -0.2, 0.9}}, {"normal", Numbers{0.0, 0.0, 2.0}}},
       {{"view", Numbers{0.2, 0.1, 0.97}}, {"normal", Numbers{0.1, 0.0, 1.0}}, {"ior_in", 1.33}, {"ior_out", 1.0}}}};
}

Job make_optics_refract_job() {
  return {kRefract,
          "Snell's law: the refracted direction (vector form) or total internal reflection, with Fresnel R and T",
          refract_params(),
          [](const Bound& b) {
            return to_json(refract_vector({b.vector3("direction"), b.number("angle_deg"), *b.vector3("normal"),
                                           *b.number("ior_in"), *b.number("ior_out")}));
          },
          {{{"ior_in", 1.0}, {"ior_out", 1.5}, {"direction", Numbers{1.0, 0.0, -1.7}}},
           {{"ior_in", 1.0}, {"ior_out", 1.5}, {"direction", Numbers{0.6, 0.0, -0.7}}},
           {{"ior_in", 1.5}, {"ior_out", 1.0}, {"angle_deg", 30.0}},
           {{"ior_in", 1.5}, {"ior_out", 1.0}, {"angle_deg", 60.0}},
           {{"ior_in", 1.0}, {"ior_out", 1.33}, {"direction", Numbers{0.2, 0.3, 0.8}}, {"normal", Numbers{0, 0, 1}}}}};
}

Job make_optics_fresnel_job() {
  return {kFresnel,
          "Fresnel reflectance of a dielectric or conductor",
          fresnel_params(),
          [](const Bound& b) {
            return to_json(fresnel_at({b.numbers("ior"), b.text("material"), *b.number("wavelength_nm"),
                                       *b.number("angle_deg"), *b.number("outside_ior")}));
          },
          {{{"ior", 1.5}, {"angle_deg", 45.0}},
           {{"ior", Numbers{0.2, 3.4}}, {"angle_deg", 60.0}},
           {{"material", std::string("Au")}, {"wavelength_nm", 550.0}, {"angle_deg", 0.0}},
           {{"material", std::string("N-BK7")}, {"angle_deg", 56.0}},
           {{"ior", 1.0}, {"outside_ior", 1.5}, {"angle_deg", 50.0}}}};
}

}  // namespace spectrad::api
