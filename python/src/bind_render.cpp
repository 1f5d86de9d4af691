// The renderer (both colour models, the comparison) and the lecture's per-vertex Phong job.
#include <chrono>
#include <filesystem>

#include <pybind11/stl.h>

#include "common.h"
#include "spectrad/api/render_request.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/upsample.h"
#include "spectrad/light/delta.h"
#include "spectrad/render/adaptive.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/render/renderer.h"
#include "spectrad/render/tools.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/visible.h"

namespace spectrad::python {
namespace {

Array xyz_image(const std::vector<XYZ>& v, int w, int h) {
  Array out(std::vector<py::ssize_t>{h, w, 3});
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) o[3 * i] = v[i].X, o[3 * i + 1] = v[i].Y, o[3 * i + 2] = v[i].Z;
  return out;
}

template <class T>
py::array_t<T> plane(const std::vector<T>& v, int w, int h) {
  py::array_t<T> out(std::vector<py::ssize_t>{h, w});
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::dict stats_dict(const render::DeltaEStats& s) {
  py::dict d;
  d["mean"] = s.mean;
  d["p95"] = s.p95;
  d["max"] = s.max;
  d["frac_gt_1"] = s.frac_gt_1;
  d["frac_gt_2_3"] = s.frac_gt_2_3;
  d["pixels"] = s.pixels;
  return d;
}

struct RenderArgs {
  api::RenderSettings rs;  ///< spp, bounces, wavelengths, seed, threads, lambda range
  int spectral_channels = 0, max_spp = 0;
  double target_noise = 0.0;
  std::string model = "spectral", mode = "both", observer, space, upsampling, size;
  py::object progress;
};

py::dict run_render(const py::object& scene_arg, const RenderArgs& a) {
  const auto given = [](const std::string& s) { return s.empty() ? std::nullopt : std::optional<std::string>(s); };
  const scene::SceneOverrides ov =
      api::scene_overrides(given(a.observer), given(a.space), given(a.upsampling), std::nullopt, "render");
  (void)api::render_mode_names().parse(a.mode, "render", "mode");
  const render::ColorModel spectral_model = api::spectral_model(a.model, "render");

  scene::Scene sc;
  if (scene_arg.is_none()) {
    sc = scene::default_scene(ov);
  } else if (py::isinstance<py::dict>(scene_arg)) {
    const std::string text = py::module_::import("json").attr("dumps")(scene_arg).cast<std::string>();
    sc = scene::parse_scene(text, "<dict>", std::filesystem::current_path().string(), ov);
  } else {
    sc = scene::load_scene(py::str(scene_arg).cast<std::string>(), ov);
  }
  if (!a.size.empty()) api::apply_size(sc, a.size, "render");
  render::RenderOptions ro = api::render_options(sc, a.rs);
  // Ctrl-C in a notebook or a terminal: the progress callback sees the signal between tiles.
  std::atomic<bool> cancel{false};
  ro.cancel = &cancel;
  const bool want_progress =
      !a.progress.is_none() && !(py::isinstance<py::bool_>(a.progress) && !a.progress.cast<bool>());
  ro.progress = [&](int done, int total) {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      cancel = true;
      return;
    }
    if (want_progress && !py::isinstance<py::bool_>(a.progress)) a.progress(done, total);
  };
  const bool both = a.mode == "both";
  std::optional<render::AdaptiveOptions> adapt;
  if (a.target_noise > 0.0) {
    if (!both) value_error("target_noise", "needs mode='both' (the noise of the models' difference)");
    render::AdaptiveOptions ad;
    ad.target_noise = a.target_noise;
    ad.max_spp = a.max_spp > 0 ? a.max_spp : sc.defaults.max_spp;
    render::check_adaptive_options(ad);
    adapt = ad;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<render::Image> spectral, rgb;
  std::optional<render::PairResult> pair;
  std::optional<render::Comparison> cmp;
  std::vector<int> ids;
  {
    py::gil_scoped_release release;
    try {
      if (both) {
        render::RenderOptions so = ro, rgbo = ro;
        so.model = spectral_model;
        so.spectral_bins = a.spectral_channels;
        rgbo.model = render::ColorModel::Rgb;
        pair = render::render_pair(sc, so, rgbo, adapt);
        spectral = std::move(pair->spectral);
        rgb = std::move(pair->rgb);
      } else {
        render::RenderOptions mo = ro;
        mo.model = a.mode == "rgb" ? render::ColorModel::Rgb : spectral_model;
        mo.spectral_bins = a.mode == "rgb" ? 0 : a.spectral_channels;
        (a.mode == "rgb" ? rgb : spectral) = render::render(sc, mo);
      }
      ids = render::object_ids(sc);
      if (spectral && rgb) cmp = render::compare(sc, *spectral, *rgb, ids, pair ? &pair->cross : nullptr);
    } catch (const render::Cancelled&) {
      py::gil_scoped_acquire acquire;
      PyErr_SetString(PyExc_KeyboardInterrupt, "render cancelled");
      throw py::error_already_set();
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int w = sc.camera.width, h = sc.camera.height;
  const XYZ white = cmp ? cmp->white : render::scene_white(sc, spectral ? *spectral : *rgb, &ids);
  const Eigen::Matrix3d Ninv = rgb_to_native_xyz_matrix(sc.space).inverse();
  py::dict out;
  out["width"] = w;
  out["height"] = h;
  out["units"] = "absolute: Y in cd m^-2 (K_m = 683 lm/W); RGB in the working space, K_m-scaled";
  out["space"] = to_string(sc.space);
  out["objects"] = plane(ids, w, h);
  std::vector<std::string> names;
  for (const auto& o : sc.objects) names.push_back(o.name);
  out["object_names"] = names;
  if (spectral) {
    out["spectral_xyz"] = xyz_image(spectral->xyz, w, h);
    Array r(std::vector<py::ssize_t>{h, w, 3});
    for (std::size_t i = 0; i < spectral->xyz.size(); ++i)
      Eigen::Map<Eigen::Vector3d>(r.mutable_data() + 3 * i) =
          Ninv * Eigen::Vector3d(spectral->xyz[i].X, spectral->xyz[i].Y, spectral->xyz[i].Z);
    out["spectral_rgb"] = r;
    out["spp_spectral"] = plane(spectral->spp_map, w, h);
    if (spectral->bin_count > 0) {
      py::array_t<float> b(std::vector<py::ssize_t>{h, w, spectral->bin_count});
      std::copy(spectral->bins.begin(), spectral->bins.end(), b.mutable_data());
      out["spectral_bins"] = b;
      Array nm(spectral->bin_count);
      const double width = (ro.lambda_max - ro.lambda_min) / spectral->bin_count;
      for (int k = 0; k < spectral->bin_count; ++k) nm.mutable_data()[k] = ro.lambda_min + (k + 0.5) * width;
      out["bin_nm"] = nm;
    }
  }
  if (rgb) {
    out["rgb_xyz"] = xyz_image(rgb->xyz, w, h);
    Array r(std::vector<py::ssize_t>{h, w, 3});
    for (std::size_t i = 0; i < rgb->rgb.size(); ++i)
      Eigen::Map<Eigen::Vector3d>(r.mutable_data() + 3 * i) = rgb->rgb[i];
    out["rgb"] = r;
    out["spp_rgb"] = plane(rgb->spp_map, w, h);
  }
  py::dict summary;
  summary["scene"] = sc.source;
  summary["seconds"] = seconds;
  summary["white"] = std::vector<double>{white.X, white.Y, white.Z};
  summary["spp"] = adapt ? py::cast("adaptive") : py::cast(ro.spp);
  summary["wavelengths"] = ro.wavelengths;
  summary["model"] = render::to_string(spectral_model);
  if (cmp) {
    out["delta_e2000"] = plane(cmp->delta_e2000, w, h);
    summary["white_source"] = cmp->white_source;
    summary["delta_e2000"] = stats_dict(cmp->stats);
    py::list rows;
    for (const auto& r : cmp->per_material) {
      py::dict d;
      d["material"] = r.material;
      d["stats"] = stats_dict(r.stats);
      d["delta_e2000_of_mean"] = r.delta_e2000_of_mean;
      d["se"] = r.se;
      d["ci95"] = std::vector<double>{r.ci_low, r.ci_high};
      d["z"] = r.z;
      d["noise_share"] = r.noise_share;
      rows.append(d);
    }
    summary["per_material"] = rows;
    if (cmp->noise) {
      out["noise"] = plane(cmp->noise_map, w, h);
      py::dict n;
      n["spectral"] = stats_dict(cmp->noise->spectral);
      n["rgb"] = stats_dict(cmp->noise->rgb);
      n["combined"] = stats_dict(cmp->noise->combined);
      n["share"] = cmp->noise->share;
      summary["noise"] = n;
    }
    if (cmp->significance) {
      out["significance"] = plane(cmp->significance_map, w, h);
      out["significant"] = plane(cmp->significance->map, w, h).attr("astype")("bool");
      py::dict s;
      s["alpha"] = cmp->significance->alpha;
      s["frac_at_alpha"] = cmp->significance->frac_at_alpha;
      s["fdr_q"] = cmp->significance->fdr_q;
      s["p_threshold"] = cmp->significance->p_threshold;
      s["significant"] = cmp->significance->significant;
      summary["significance"] = s;
    }
  }
  out["summary"] = summary;
  return out;
}

std::array<double, 3> rgb3(const py::handle& h, const char* what) {
  if (py::isinstance<py::float_>(h) || py::isinstance<py::int_>(h)) {
    const double v = h.cast<double>();
    return {v, v, v};
  }
  const auto v = vec3(h.cast<Array>(), what);
  return {v[0], v[1], v[2]};
}

}  // namespace

void bind_render(py::module_& m) {
  m.def(
      "render",
      [](const py::object& scene, int spp, const std::string& size, int bounces, int wavelengths, long long seed,
         int threads, const std::string& model, const std::string& mode, const std::string& observer,
         const std::string& space, const std::string& upsampling, double target_noise, int max_spp,
         int spectral_channels, double lambda_min, double lambda_max, const py::object& progress) {
        RenderArgs a;
        a.rs.spp = spp;
        a.size = size;
        a.rs.bounces = bounces;
        a.rs.wavelengths = wavelengths;
        a.rs.seed = seed;
        a.rs.threads = threads;
        a.model = model;
        a.mode = mode;
        a.observer = observer;
        a.space = space;
        a.upsampling = upsampling;
        a.target_noise = target_noise;
        a.max_spp = max_spp;
        a.spectral_channels = spectral_channels;
        a.rs.lambda_min = lambda_min;
        a.rs.lambda_max = lambda_max;
        a.progress = progress;
        return run_render(scene, a);
      },
      py::arg("scene") = py::none(), py::arg("spp") = 0, py::arg("size") = "", py::arg("bounces") = -1,
      py::arg("wavelengths") = 0, py::arg("seed") = -1, py::arg("threads") = 0, py::arg("model") = "spectral",
      py::arg("mode") = "both", py::arg("observer") = "", py::arg("space") = "", py::arg("upsampling") = "",
      py::arg("target_noise") = 0.0, py::arg("max_spp") = 0, py::arg("spectral_channels") = 0,
      py::arg("lambda_min") = kVisibleMinNm, py::arg("lambda_max") = kVisibleMaxNm, py::arg("progress") = py::none(),
      R"(Renders a scene in both colour models and compares them (the `spectrad render` job, in memory).

scene: None (the built-in default scene), a path to a JSON scene, or a dict in the same format
(docs/scene-format.md; relative file names resolve against the working directory). Options as in
`spectrad render` (0 / -1 / '': the scene's defaults): spp, size 'WxH', bounces, wavelengths, seed,
threads, model 'spectral'|'bands', mode 'both'|'spectral'|'rgb', observer, space, upsampling,
target_noise (adaptive, RMS CIEDE2000 per pixel), max_spp, spectral_channels (bins over
[lambda_min, lambda_max]), progress (a callable(done, total): with mode 'both' the share of the whole
render's sample pairs, pilot and rounds included, as (done, 10000); one model alone, its tiles). Ctrl-C
cancels between tiles.
Returns a dict of numpy images (H, W, ...): spectral_xyz, spectral_rgb, rgb, rgb_xyz (absolute, Y in
cd m^-2), delta_e2000, noise, significance, significant, spp_spectral, spp_rgb, spectral_bins and
bin_nm, objects (ids into object_names), and 'summary' (white, Delta E statistics, per-material table,
noise, significance, seconds).)");

  m.def(
      "phong_vertices",
      [](const Array& vertices, const Array& view, const std::vector<py::dict>& lights, const py::object& ambient,
         const py::object& diffuse, const py::object& specular, double shininess, const std::string& highlight,
         const py::object& global_ambient, bool clamp, bool viewer_at_infinity) {
        const Rows r = rows_of(vertices, 6, "vertices");
        std::vector<shade::Vertex> v(r.n);
        for (std::size_t i = 0; i < r.n; ++i) {
          const double* p = vertices.data() + 6 * i;
          v[i] = {Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(p[3], p[4], p[5])};
        }
        shade::Viewer eye;
        eye.at_infinity = viewer_at_infinity;
        eye.vector = vec3(view, "view");
        if (viewer_at_infinity) {
          if (!(eye.vector.norm() > 0.0)) value_error("view", "a direction needs a non-zero length");
          eye.vector.normalize();
        }
        std::vector<light::LightPtr> ls;
        for (const auto& d : lights) {
          const auto colour = rgb3(d.contains("colour") ? d["colour"] : py::handle(py::float_(1.0)), "colour");
          auto e = light::Emission::rgb_only(Eigen::Vector3d(colour[0], colour[1], colour[2]));
          if (d.contains("direction")) {
            Eigen::Vector3d l = vec3(d["direction"].cast<Array>(), "direction");
            if (!(l.norm() > 0.0)) value_error("lights", "a light's direction needs a non-zero length");
            ls.push_back(std::make_shared<light::DirectionalLight>(l.normalized(), std::move(e)));
          } else if (d.contains("position")) {
            light::Attenuation att{1.0, 0.0, 0.0};
            if (d.contains("attenuation")) {
              const auto abc = vec3(d["attenuation"].cast<Array>(), "attenuation");
              att = {abc[0], abc[1], abc[2]};
            }
            ls.push_back(std::make_shared<light::PointLight>(vec3(d["position"].cast<Array>(), "position"),
                                                             std::move(e), std::nullopt, att));
          } else {
            value_error("lights", "each light needs 'direction' (towards the light, at infinity) or 'position'");
          }
        }
        shade::Material mat;
        mat.ambient = rgb3(ambient, "ambient");
        mat.diffuse = rgb3(diffuse, "diffuse");
        mat.specular = rgb3(specular, "specular");
        mat.shininess = shininess;
        if (highlight == "light")
          mat.highlight = shade::Highlight::Light;
        else if (highlight == "surface")
          mat.highlight = shade::Highlight::Surface;
        else
          value_error("highlight", "'" + highlight + "': use light (plastic) or surface (metal)");
        const shade::ShadeResult res = shade::shade(v, eye, ls, mat, rgb3(global_ambient, "global_ambient"), clamp);
        Array out = make_array(r.lead, {6});
        for (std::size_t i = 0; i < r.n; ++i) {
          double* o = out.mutable_data() + 6 * i;
          o[0] = v[i].p.x(), o[1] = v[i].p.y(), o[2] = v[i].p.z();
          o[3] = res.colour[i][0], o[4] = res.colour[i][1], o[5] = res.colour[i][2];
        }
        return out;
      },
      py::arg("vertices"), py::arg("view") = std::vector<double>{0, 0, 1}, py::arg("lights") = std::vector<py::dict>{},
      py::arg("ambient") = 0.0, py::arg("diffuse") = 0.0, py::arg("specular") = 0.0, py::arg("shininess") = 1.0,
      py::arg("highlight") = "light", py::arg("global_ambient") = 1.0, py::arg("clamp") = true,
      py::arg("viewer_at_infinity") = true,
      R"(The lecture's per-vertex Phong job: (..., 6) vertices [x, y, z, nx, ny, nz] -> (..., 6) [x, y, z, r, g, b].

L = A k_a + sum_lights E_l (k_d max(0, n . l) + k_s max(0, e . r)^s), r = 2 (n . l) n - l,
E_l = colour / (a + b d + c d^2) for a light at a position (attenuation (a, b, c), default (1, 0, 0):
none), colour for one at infinity (render/phong_shade.h). view: the direction towards the viewer
(at infinity) or its position (viewer_at_infinity=False). lights: dicts with 'direction' (towards
the light) or 'position', 'colour' (RGB or a number) and 'attenuation'. Coefficients are RGB
triples or numbers; highlight 'light' (plastic) or 'surface' (metal: k_s times the surface colour).
clamp limits r, g, b to [0, 1]. Normals need not be unit length (they are normalised).)");
}

}  // namespace spectrad::python
