#include "spectrad/api/job.h"

#include <algorithm>

#include "spectrad/error.h"

#ifndef SPECTRAD_VERSION
#error "SPECTRAD_VERSION is set by lib/CMakeLists.txt from the project's version"
#endif

namespace spectrad::api {

// The jobs' registrations: one line each (each job is its own file under api/).
Job make_optics_reflect_job();
Job make_optics_refract_job();
Job make_optics_fresnel_job();
Job make_radiometry_photons_job();
Job make_radiometry_solid_angle_job();
Job make_radiometry_blackbody_job();
Job make_radiometry_irradiance_job();
Job make_radiometry_flux_job();
Job make_color_xyz_job();
Job make_color_delta_e_job();
Job make_color_cct_job();
Job make_color_cri_job();
Job make_color_upsample_job();
Job make_spectrum_show_job();
Job make_diverge_job();
Job make_brdf_eval_job();
Job make_brdf_albedo_job();
Job make_brdf_check_job();
Job make_render_job();
Job make_compare_job();
Job make_convert_job();
Job make_merge_job();
Job make_shade_job();

Bound::Bound(const std::string& job, const std::vector<ParamSpec>& params, const Args& args)
    : job_(job), params_(&params) {
  for (const Arg& a : args) {
    std::size_t index = params.size();
    for (std::size_t i = 0; i < params.size() && index == params.size(); ++i) {
      if (params[i].name == a.name) index = i;
      for (const std::string& other : params[i].aliases)
        if (other == a.name) index = i;
      for (const std::string& old : params[i].deprecated_names)
        if (old == a.name) {
          index = i;
          warnings_.push_back("'" + old + "' is deprecated: use '" + params[i].name + "' (removed in " +
                              kDeprecatedRemovedIn + ")");
        }
    }
    if (index == params.size()) {
      std::vector<std::string> names;
      names.reserve(params.size());
      for (const ParamSpec& p : params) names.push_back(p.name);
      throw InputError({job, 0, a.name}, "not a parameter of " + job + "; its parameters: " + join(names, ", "));
    }
    if (std::holds_alternative<std::monostate>(a.value)) continue;  // given as "none": the default
    for (const auto& [i, v] : values_)
      if (i == index) throw InputError({job, 0, params[index].name}, "given twice");
    values_.emplace_back(index, a.value);
  }
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].required && !given(params[i].name))
      throw InputError({job, 0, params[i].name}, "required: " + params[i].help);
}

const ParamSpec& Bound::spec(std::string_view name) const { return find_param(*params_, name); }

const Value* Bound::value(std::string_view name) const {
  const ParamSpec& p = spec(name);
  const auto index = static_cast<std::size_t>(&p - params_->data());
  for (const auto& [i, v] : values_)
    if (i == index) return &v;
  if (!std::holds_alternative<std::monostate>(p.default_value)) return &p.default_value;
  return nullptr;
}

bool Bound::given(std::string_view name) const {
  const ParamSpec& p = spec(name);
  const auto index = static_cast<std::size_t>(&p - params_->data());
  return std::any_of(values_.begin(), values_.end(), [&](const auto& iv) { return iv.first == index; });
}

std::optional<double> Bound::number(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_number(spec(name), *v, job_);
}

std::optional<Vec3> Bound::vector3(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_vector3(spec(name), *v, job_);
}

std::optional<std::vector<double>> Bound::numbers(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_numbers(spec(name), *v, job_);
}

std::optional<std::string> Bound::text(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_text(spec(name), *v, job_);
}

std::optional<std::vector<std::string>> Bound::texts(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_texts(spec(name), *v, job_);
}

std::optional<std::vector<std::vector<double>>> Bound::points(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_points(spec(name), *v, job_);
}

std::optional<std::int64_t> Bound::integer(std::string_view name) const {
  const std::optional<double> v = number(name);
  if (!v) return std::nullopt;
  return check_integer(spec(name), *v, job_);
}

std::optional<std::vector<std::string>> Bound::names(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_names(spec(name), *v, job_);
}

std::optional<std::variant<double, std::string>> Bound::spectrum(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  return to_spectrum(spec(name), *v, job_);
}

std::optional<std::string> Bound::choice(std::string_view name) const {
  const Value* v = value(name);
  if (!v) return std::nullopt;
  const ParamSpec& p = spec(name);
  return p.choices[check_choice(p, to_text(p, *v, job_), job_)];
}

bool Bound::flag(std::string_view name) const {
  const Value* v = value(name);
  return v != nullptr && to_flag(spec(name), *v, job_);
}

const ParamSpec& Job::param(std::string_view n) const { return find_param(params, n); }

Report Job::run(const Args& args, std::vector<std::string>* warnings, const RunContext& context) const {
  const Bound b(name, params, args);
  if (warnings) warnings->insert(warnings->end(), b.warnings().begin(), b.warnings().end());
  return run_in_context ? run_in_context(b, context) : run_bound(b);
}

std::string Job::python_name() const {
  std::string s = name;
  std::replace(s.begin(), s.end(), ' ', '_');
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

const std::vector<Job>& jobs() {
  static const std::vector<Job> all = {
      make_optics_reflect_job(),          // optics_jobs.cpp
      make_optics_refract_job(),          // optics_jobs.cpp
      make_optics_fresnel_job(),          // optics_jobs.cpp
      make_radiometry_solid_angle_job(),  // solid_angle_job.cpp
      make_radiometry_irradiance_job(),   // flux_jobs.cpp
      make_radiometry_flux_job(),         // flux_jobs.cpp
      make_radiometry_blackbody_job(),    // blackbody_job.cpp
      make_radiometry_photons_job(),      // photons_job.cpp
      make_color_xyz_job(),               // color_jobs.cpp
      make_color_delta_e_job(),           // color_jobs.cpp
      make_color_cct_job(),               // color_jobs.cpp
      make_color_cri_job(),               // color_jobs.cpp
      make_color_upsample_job(),          // color_jobs.cpp
      make_brdf_eval_job(),               // brdf_jobs.cpp
      make_brdf_albedo_job(),             // brdf_jobs.cpp
      make_brdf_check_job(),              // brdf_jobs.cpp
      make_spectrum_show_job(),           // spectrum_jobs.cpp
      make_diverge_job(),                 // spectrum_jobs.cpp
      make_render_job(),                  // render_job.cpp
      make_merge_job(),                   // shard_jobs.cpp
      make_compare_job(),                 // compare_job.cpp
      make_convert_job(),                 // convert_job.cpp
      make_shade_job(),                   // shade_job.cpp
  };
  return all;
}

const Job& job(std::string_view name) {
  for (const Job& j : jobs())
    if (j.name == name) return j;
  std::vector<std::string> names;
  names.reserve(jobs().size());
  for (const Job& j : jobs()) names.push_back(j.name);
  throw InputError({"job", 0, std::string(name)}, "no such job; choose one of " + join(names, ", "));
}

const char* version() { return SPECTRAD_VERSION; }

}  // namespace spectrad::api
