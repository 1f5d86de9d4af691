#pragma once
// The optics jobs (spectrad optics reflect | refract | fresnel; Python's optics_reflect, ...,
// and the vectorised reflect, refract, fresnel_* over arrays): typed requests, their one
// validation, typed reports and their JSON (api/job.h).
//
// Directions follow params.h's rule (finite, non-zero, normalised). The incident light is
// given as `direction` d, the way it travels (towards the surface), or, for reflect, as the
// lecture's `view` V (from the surface towards the viewer); the normal is turned to face the
// incoming light (d . n < 0, or V . n > 0) when given the other way (normal_flipped).
//   reflect:  r = d - 2 (d . n) n,  or  R = 2 (N . V) N - V
//   refract:  Snell's law in vector form, optics/optics.h (with wi = -d)
//   Fresnel:  optics/fresnel.h (Born & Wolf Sec. 1.5; conductors Sec. 14.2)
#include <optional>
#include <string>

#include "spectrad/api/job.h"
#include "spectrad/optics/fresnel.h"

namespace spectrad::api {

struct ReflectRequest {
  std::optional<Vec3> direction;  ///< the way the light travels, towards the surface
  std::optional<Vec3> view;       ///< from the surface towards the viewer (exactly one of the two)
  Vec3 normal = Vec3(0.0, 0.0, 1.0);
  std::optional<double> ior_in, ior_out;  ///< both or neither: Fresnel R and T
};

struct ReflectReport {
  std::optional<Vec3> direction, view;  ///< as given, normalised
  Vec3 normal;                          ///< unit, facing the light or the viewer
  bool normal_flipped = false;
  Vec3 reflected;          ///< unit: the way the reflected light travels (away from the surface)
  double angle_deg = 0.0;  ///< of incidence = of reflection [deg]
  std::optional<FresnelResult> fresnel;
  std::optional<double> ior_in, ior_out;
};

ReflectReport reflect_vector(const ReflectRequest& r);
Report to_json(const ReflectReport& r);

struct RefractRequest {
  std::optional<Vec3> direction;    ///< the way the light travels, towards the surface
  std::optional<double> angle_deg;  ///< or the angle of incidence [deg] (plane x-z, normal +z)
  Vec3 normal = Vec3(0.0, 0.0, 1.0);
  double ior_in = 0.0, ior_out = 0.0;  ///< required; > 0
};

struct RefractReport {
  bool tir = false;  ///< total internal reflection
  Vec3 direction, normal;
  bool normal_flipped = false;
  Vec3 reflected;
  std::optional<Vec3> refracted;  ///< unit, travelling into the second medium; none under TIR
  double angle_in_deg = 0.0;
  std::optional<double> angle_out_deg, critical_angle_deg;
  double brewster_angle_deg = 0.0;
  double ior_in = 0.0, ior_out = 0.0;
  FresnelResult fresnel;
};

RefractReport refract_vector(const RefractRequest& r);
Report to_json(const RefractReport& r);

struct FresnelRequest {
  std::optional<std::vector<double>> ior;  ///< n, or n,k of the far side
  std::optional<std::string> material;     ///< or a catalogue metal or glass (exactly one)
  double wavelength_nm = 587.5618;         ///< for a material (the helium d line)
  double angle_deg = 0.0;                  ///< angle of incidence [deg], in [0, 90]
  double outside_ior = 1.0;                ///< index of the incident medium
};

struct FresnelReport {
  FresnelResult fresnel;
  std::optional<double> schlick;  ///< dielectrics only
  double n = 0.0, k = 0.0;        ///< the far side's complex index (k > 0: a conductor)
  double outside_ior = 1.0, angle_deg = 0.0;
  std::optional<std::string> material;  ///< when given by name, with its wavelength [nm]
  std::optional<double> wavelength_nm;
};

FresnelReport fresnel_at(const FresnelRequest& r);
Report to_json(const FresnelReport& r);

}  // namespace spectrad::api
