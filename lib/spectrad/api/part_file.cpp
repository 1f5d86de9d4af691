#include "spectrad/api/part_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "spectrad/api/vocabularies.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/io/digest.h"
#include "spectrad/io/exr.h"
#include "spectrad/io/text.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad::api {

namespace {

constexpr const char* kPartFormat = "spectrad part 1";
constexpr const char* kPilotFormat = "spectrad pilot plan 1";
constexpr const char* kPart = "spectrad.part.";
constexpr const char* kPilot = "spectrad.pilot.";

const char* side_of(render::ColorModel m) { return m == render::ColorModel::Rgb ? "rgb" : "spectral"; }

void add_file(io::Digest& d, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot be read (the scene reads it)");
  std::vector<char> buf(1 << 20);
  std::uint64_t total = 0;
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    d.add(buf.data(), got);
    total += got;
  }
  d.add(&total, sizeof total);
}

// The digest of an EXR's attributes under `prefix` (but the digest's own) and of every UINT
// channel, in name order.
std::string content_digest(const io::ExrImage& im, const std::string& prefix) {
  io::Digest d;
  for (const auto& [k, v] : im.attributes)
    if (k.rfind(prefix, 0) == 0 && k != prefix + "digest") d.add(k).add(v);
  for (const auto& [name, words] : im.uint_channels) {
    d.add(name);
    d.add_words(words.data(), words.size());
  }
  return d.hex();
}

// Reading one file's attributes: each named in the refusal.
struct Reader {
  const io::ExrImage& im;
  std::string path, prefix;
  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw InputError({path, 0, field}, why);
  }
  const std::string& text(const std::string& key) const {
    const auto it = im.attributes.find(prefix + key);
    if (it == im.attributes.end()) fail(prefix + key, "missing (not a complete spectrad file of this kind)");
    return it->second;
  }
  Report json(const std::string& key) const {
    try {
      return Report::parse(text(key));
    } catch (const Report::exception& e) {
      fail(prefix + key, std::string("is not JSON: ") + e.what());
    }
  }
  double number(const std::string& key) const {
    const std::string& t = text(key);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(v) || v < 0.0)
      fail(prefix + key, "'" + t + "' is not a number >= 0");
    return v;
  }
  render::Counters counters(const std::string& key) const {
    const Report j = json(key);
    render::Counters c;
    try {
      c.nan = j.at("nan").get<long long>();
      c.inf = j.at("inf").get<long long>();
      c.zero_pdf = j.at("zero_pdf").get<long long>();
      c.samples = j.at("samples").get<long long>();
      c.rays = j.at("rays").get<long long>();
    } catch (const Report::exception& e) {
      fail(prefix + key, std::string("is not a counters object: ") + e.what());
    }
    return c;
  }
  const std::vector<std::uint32_t>& channel(const std::string& name) const {
    const auto it = im.uint_channels.find(name);
    if (it == im.uint_channels.end()) fail(name, "channel missing (the part is incomplete)");
    return it->second;
  }
  void check_digest() const {
    const std::string want = text("digest"), got = content_digest(im, prefix);
    if (want != got)
      fail(prefix + "digest",
           "the file's contents do not match their digest (" + got + ", recorded " + want + "): the file is corrupted");
  }
};

void put_double(io::ExrImage& im, const std::string& name, const std::vector<double>& v, std::size_t stride,
                std::size_t offset) {
  const std::size_t n = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height);
  auto& hi = im.uint_channels[name + ".hi"];
  auto& lo = im.uint_channels[name + ".lo"];
  hi.resize(n);
  lo.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(v[i * stride + offset]);
    hi[i] = static_cast<std::uint32_t>(bits >> 32);
    lo[i] = static_cast<std::uint32_t>(bits & 0xffffffffu);
  }
}

void get_double(const Reader& r, const std::string& name, std::vector<double>& v, std::size_t stride,
                std::size_t offset) {
  const auto& hi = r.channel(name + ".hi");
  const auto& lo = r.channel(name + ".lo");
  const auto w = static_cast<std::size_t>(r.im.width);
  for (std::size_t i = 0; i < hi.size(); ++i) {
    const double x = std::bit_cast<double>(static_cast<std::uint64_t>(hi[i]) << 32 | lo[i]);
    if (!std::isfinite(x))
      r.fail(name, "not a finite number at pixel (" + std::to_string(i % w) + ", " + std::to_string(i / w) + ")");
    v[i * stride + offset] = x;
  }
}

void put_need(io::ExrImage& im, const std::vector<int>& need) {
  auto& c = im.uint_channels["plan.need"];
  c.resize(need.size());
  for (std::size_t i = 0; i < need.size(); ++i) c[i] = static_cast<std::uint32_t>(need[i]);
}

std::vector<int> get_need(const Reader& r, int max_spp) {
  const auto& c = r.channel("plan.need");
  std::vector<int> need(c.size());
  const auto w = static_cast<std::size_t>(r.im.width);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] < 1 || c[i] > static_cast<std::uint32_t>(max_spp))
      r.fail("plan.need", std::to_string(c[i]) + " at pixel (" + std::to_string(i % w) + ", " + std::to_string(i / w) +
                              ") is outside [1, max_spp = " + std::to_string(max_spp) + "]");
    need[i] = static_cast<int>(c[i]);
  }
  return need;
}

// The sampling settings both the identity (resolved: render::RenderOptions) and the request (as
// given: RenderSettings) record, under the same keys.
template <class Settings>
void sampling_json(Report& j, const Settings& s) {
  j["wavelengths"] = s.wavelengths;
  j["bounces"] = s.bounces;
  j["seed"] = s.seed;
  j["lambda_min"] = s.lambda_min;
  j["lambda_max"] = s.lambda_max;
  j["wavelength_density"] = render::to_string(s.density);
  j["sampler"] = render::to_string(s.sampler);
  j["dispersion"] = render::to_string(s.dispersion);
  j["fluorescence"] = render::to_string(s.fluorescence);
  j["split_children"] = s.split_children;
  j["direct_colour"] = render::to_string(s.direct_colour);
}

template <class T>
std::optional<T> opt(const Report& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<T>();
}

}  // namespace

std::string ShardSet::text() const {
  std::string s;
  for (const auto& [a, b] : ranges)
    s += (s.empty() ? "" : ",") + std::to_string(a) + (b - a > 1 ? "-" + std::to_string(b - 1) : "");
  return s + "/" + std::to_string(count);
}

int ShardSet::size() const {
  int n = 0;
  for (const auto& [a, b] : ranges) n += b - a;
  return n;
}

int ShardSet::share(int size) const {
  int n = 0;
  for (const auto& [a, b] : ranges)
    n += static_cast<int>(static_cast<long long>(size) * b / count - static_cast<long long>(size) * a / count);
  return n;
}

ShardSet ShardSet::joined(const ShardSet& o) const {
  ShardSet u{count, ranges};
  u.ranges.insert(u.ranges.end(), o.ranges.begin(), o.ranges.end());
  std::sort(u.ranges.begin(), u.ranges.end());
  std::vector<std::pair<int, int>> merged;
  for (const auto& r : u.ranges)
    if (!merged.empty() && merged.back().second == r.first)
      merged.back().second = r.second;
    else
      merged.push_back(r);
  u.ranges = std::move(merged);
  return u;
}

ShardSet parse_shard_set(std::string_view text, const std::string& where, const std::string& field) {
  const std::size_t slash = text.rfind('/');
  const auto bad = [&](const std::string& why) -> void {
    throw InputError({where, 0, field}, "'" + std::string(text) + "' " + why);
  };
  if (slash == std::string_view::npos) bad("is not K/N or a-b,c/N");
  // The count and each index through render::parse_shard's rules ("K/N").
  const std::string n = std::string(text.substr(slash + 1));
  ShardSet s;
  s.count = render::parse_shard("0/" + n, where, field).count;
  const std::string_view list = text.substr(0, slash);
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string_view item = list.substr(at, comma - at);
    const std::size_t dash = item.find('-');
    const int a = render::parse_shard(std::string(item.substr(0, dash)) + "/" + n, where, field).index;
    const int b = dash == std::string_view::npos
                      ? a
                      : render::parse_shard(std::string(item.substr(dash + 1)) + "/" + n, where, field).index;
    if (b < a || (!s.ranges.empty() && a < s.ranges.back().second)) bad("does not list its shards ascending and apart");
    s.ranges.emplace_back(a, b + 1);
    at = comma + 1;
  }
  s = ShardSet{s.count, {}}.joined(s);
  return s;
}

Report counters_json(const render::Counters& c) {
  return {{"nan", c.nan}, {"inf", c.inf}, {"zero_pdf", c.zero_pdf}, {"samples", c.samples}, {"rays", c.rays}};
}

render::Counters counters_from_json(const Report& j) {
  render::Counters c;
  c.nan = j.at("nan").get<long long>();
  c.inf = j.at("inf").get<long long>();
  c.zero_pdf = j.at("zero_pdf").get<long long>();
  c.samples = j.at("samples").get<long long>();
  c.rays = j.at("rays").get<long long>();
  return c;
}

std::string scene_digest(const RenderRequest& q, const scene::Scene& sc) {
  io::Digest d;
  if (q.scene)
    add_file(d, *q.scene);
  else if (q.scene_json)
    d.add(*q.scene_json);
  else
    d.add(scene::default_scene_json());
  for (const std::string& f : sc.files) add_file(d, f);
  if (q.overrides.images)
    for (const auto& [name, im] : *q.overrides.images) {
      d.add(name);
      d.add(&im.width, sizeof im.width).add(&im.height, sizeof im.height).add(&im.channels, sizeof im.channels);
      for (const auto& c : im.channel_names) d.add(c);
      d.add(im.pixels.data(), im.pixels.size() * sizeof(float));
    }
  return d.hex();
}

Report render_identity(const RenderRequest& q, const scene::Scene& sc, const render::RenderOptions& ro,
                       const std::optional<render::AdaptiveOptions>& ad) {
  Report j;
  j["version"] = version();
  j["scene_digest"] = scene_digest(q, sc);
  j["width"] = sc.camera.width;
  j["height"] = sc.camera.height;
  j["mode"] = render_mode_names().name_of(q.mode);
  j["spectral_model"] = render::to_string(q.model);
  j["spp"] = ad ? Report(nullptr) : Report(ro.spp);
  j["adaptive"] = ad ? Report{{"target_noise", ad->target_noise},
                              {"pilot_spp", ad->pilot_spp},
                              {"min_spp", ad->min_spp},
                              {"max_spp", ad->max_spp}}
                     : Report(nullptr);
  sampling_json(j, ro);
  j["observer"] = observer_names().name_of(sc.observer);
  j["space"] = rgb_space_names().name_of(sc.space);
  j["upsampling"] = upsample_method_names().name_of(sc.upsampling);
  j["spectral_channels"] = q.spectral_channels;
  j["use_plan"] = q.use_plan;
  return j;
}

Report request_json(const RenderRequest& q) {
  Report j;
  std::error_code ec;
  j["scene"] = q.scene ? Report(std::filesystem::absolute(*q.scene, ec).string()) : Report(nullptr);
  j["scene_json"] = q.scene_json ? Report(*q.scene_json) : Report(nullptr);
  const auto& o = q.overrides;
  j["observer"] = o.observer ? Report(observer_names().name_of(*o.observer)) : Report(nullptr);
  j["space"] = o.space ? Report(rgb_space_names().name_of(*o.space)) : Report(nullptr);
  j["upsampling"] = o.upsampling ? Report(upsample_method_names().name_of(*o.upsampling)) : Report(nullptr);
  j["extrapolate"] = o.extrapolate ? Report(file_extrapolation_names().name_of(*o.extrapolate)) : Report(nullptr);
  j["lenient"] = o.lenient;
  j["size"] = q.size ? Report(*q.size) : Report(nullptr);
  j["mode"] = render_mode_names().name_of(q.mode);
  j["model"] = render::to_string(q.model);
  const RenderSettings& s = q.settings;
  j["spp"] = s.spp;
  sampling_json(j, s);
  j["spectral_channels"] = q.spectral_channels;
  j["target_delta_e"] = q.target_delta_e ? Report(*q.target_delta_e) : Report(nullptr);
  j["target_noise"] = q.target_noise ? Report(*q.target_noise) : Report(nullptr);
  j["max_spp"] = q.max_spp ? Report(*q.max_spp) : Report(nullptr);
  j["pilot_spp"] = q.pilot_spp ? Report(*q.pilot_spp) : Report(nullptr);
  j["time_limit"] = q.time_limit_s ? Report(*q.time_limit_s) : Report(nullptr);
  Report probes = Report::array();
  for (const auto& p : q.probes) probes.push_back({p[0], p[1]});
  j["probes"] = probes;
  j["use_plan"] = q.use_plan;
  return j;
}

RenderRequest request_from_json(const Report& j, const std::string& where) {
  RenderRequest q;
  try {
    q.scene = opt<std::string>(j, "scene");
    q.scene_json = opt<std::string>(j, "scene_json");
    q.overrides = scene_overrides(opt<std::string>(j, "observer"), opt<std::string>(j, "space"),
                                  opt<std::string>(j, "upsampling"), opt<std::string>(j, "extrapolate"), where);
    q.overrides.lenient = j.value("lenient", false);
    q.size = opt<std::string>(j, "size");
    q.mode = render_mode_names().parse(j.at("mode").get<std::string>(), where, "mode");
    q.model = spectral_model(j.at("model").get<std::string>(), where);
    RenderSettings& s = q.settings;
    s.spp = j.at("spp").get<int>();
    s.wavelengths = j.at("wavelengths").get<int>();
    s.bounces = j.at("bounces").get<int>();
    s.seed = j.at("seed").get<long long>();
    s.lambda_min = j.at("lambda_min").get<double>();
    s.lambda_max = j.at("lambda_max").get<double>();
    s.density = render::parse_wavelength_density(j.at("wavelength_density").get<std::string>());
    s.sampler = render::parse_sampler(j.at("sampler").get<std::string>());
    s.dispersion = render::parse_dispersion(j.at("dispersion").get<std::string>());
    s.fluorescence = render::parse_dispersion(j.value("fluorescence", std::string("terminate")));
    s.split_children = j.at("split_children").get<int>();
    // Parts written before the option existed were rendered with the sampled estimator.
    s.direct_colour = render::parse_direct_colour(j.value("direct_colour", std::string("sampled")));
    q.spectral_channels = j.at("spectral_channels").get<int>();
    q.target_delta_e = opt<double>(j, "target_delta_e");
    q.target_noise = opt<double>(j, "target_noise");
    q.max_spp = opt<int>(j, "max_spp");
    q.pilot_spp = opt<int>(j, "pilot_spp");
    q.time_limit_s = opt<double>(j, "time_limit");
    for (const auto& p : j.at("probes")) q.probes.push_back({p.at(0).get<int>(), p.at(1).get<int>()});
    q.use_plan = j.at("use_plan").get<bool>();
  } catch (const Report::exception& e) {
    throw InputError({where, 0, "request"}, std::string("is not a render request: ") + e.what());
  } catch (const InputError& e) {
    throw InputError({where, 0, "request"}, std::string("is not a render request: ") + e.what());
  }
  return q;
}

std::string plan_label(const render::SamplePlan& plan) {
  if (plan.need.empty()) return "fixed " + std::to_string(plan.spp);
  io::Digest d;
  d.add(&plan.pilot_spp, sizeof plan.pilot_spp);
  d.add(plan.need.data(), plan.need.size() * sizeof(int));
  return "adaptive " + d.hex();
}

std::string identity_difference(const Report& a, const Report& b, const std::string& b_name) {
  for (auto it = a.begin(); it != a.end(); ++it) {
    const Report bv = b.contains(it.key()) ? b.at(it.key()) : Report(nullptr);
    if (it.value() != bv) return it.key() + " is " + it.value().dump() + " where " + b_name + " has " + bv.dump();
  }
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) return it.key() + " is missing where " + b_name + " has " + it.value().dump();
  return "";
}

void write_part(const std::string& path, const PartFile& p, bool overwrite) {
  if (p.models.empty()) throw Error("write_part: no models");
  io::ExrImage im;
  im.width = p.models[0].width;
  im.height = p.models[0].height;
  const std::string pre = kPart;
  std::string sides;
  for (const render::PartSums& m : p.models) {
    const std::string side = side_of(m.model);
    sides += (sides.empty() ? "" : ",") + side;
    for (int j = 0; j < m.slots; ++j) {
      const std::string u = side + ".u" + std::to_string(j);
      auto& n = im.uint_channels[u + ".n"];
      n.resize(static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height));
      for (std::size_t i = 0; i < n.size(); ++i) n[i] = m.taken[i * static_cast<std::size_t>(m.slots) + j];
      for (int c = 0; c < 3; ++c)
        put_double(im, u + "." + "XYZ"[c], m.sum, static_cast<std::size_t>(m.slots) * 3,
                   static_cast<std::size_t>(j) * 3 + static_cast<std::size_t>(c));
    }
    for (int b = 0; b < m.bin_count; ++b)
      put_double(im, side + ".bin" + std::to_string(b), m.bins, static_cast<std::size_t>(m.bin_count),
                 static_cast<std::size_t>(b));
    for (const auto& [what, value] :
         {std::pair{"counters.", counters_json(m.counters).dump()}, std::pair{"seconds.", short_number(m.seconds)},
          std::pair{"notes.", Report(m.plan).dump()}}) {
      std::string key = pre;
      key.append(what).append(side);
      im.attributes[key] = value;
    }
  }
  if (!p.need.empty()) put_need(im, p.need);
  im.attributes[pre + "format"] = kPartFormat;
  im.attributes[pre + "version"] = version();
  im.attributes[pre + "identity"] = p.identity.dump();
  im.attributes[pre + "request"] = p.request.dump();
  im.attributes[pre + "shard"] = p.shard.text();
  im.attributes[pre + "plan"] = p.plan;
  im.attributes[pre + "pilotSpp"] = std::to_string(p.pilot_spp);
  im.attributes[pre + "models"] = sides;
  im.attributes[pre + "slots"] = std::to_string(p.models[0].slots);
  im.attributes[pre + "seconds"] = short_number(p.seconds);
  im.attributes[pre + "threads"] = std::to_string(p.threads);
  im.attributes[pre + "pilot"] = p.pilot.dump();
  im.attributes[pre + "digest"] = content_digest(im, pre);
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(path, ec))
    throw InputError({"render", 0, "output"}, "'" + path + "' exists (`force` replaces it)");
  io::write_exr(path, im, true);
}

PartFile read_part(const std::string& path, bool data) {
  PartFile p;
  io::ExrImage scratch;
  read_part_into(path, p, scratch, data);
  return p;
}

void read_part_into(const std::string& path, PartFile& p, io::ExrImage& im, bool data) {
  io::read_exr_into(path, im, 64L * 1024 * 1024, data);
  const Reader r{im, path, kPart};
  const auto f = im.attributes.find(std::string(kPart) + "format");
  if (f == im.attributes.end() || f->second != kPartFormat)
    r.fail(std::string(kPart) + "format", f == im.attributes.end()
                                              ? "missing: not a spectrad part file"
                                              : "'" + f->second + "' is not '" + kPartFormat + "'");
  if (data) r.check_digest();
  std::vector<render::PartSums> models = std::move(p.models);  // their storage reused
  p.models.clear();
  p.need.clear();
  p.path = path;
  p.identity = r.json("identity");
  p.request = r.json("request");
  if (!p.identity.is_object()) r.fail(std::string(kPart) + "identity", "is not a JSON object");
  p.shard = parse_shard_set(r.text("shard"), path, std::string(kPart) + "shard");
  p.plan = r.text("plan");
  p.pilot_spp = static_cast<int>(r.number("pilotSpp"));
  p.seconds = r.number("seconds");
  p.threads = static_cast<int>(r.number("threads"));
  p.pilot = r.json("pilot");
  if (!p.pilot.is_null()) {
    try {
      (void)p.pilot.at("seconds").get<double>();
      (void)p.pilot.at("pixels_at_max_spp").get<long long>();
      for (const char* side : {"spectral", "rgb"})
        for (const char* k : {"nan", "inf", "zero_pdf", "samples", "rays"})
          (void)p.pilot.at("counters").at(side).at(k).get<long long>();
    } catch (const Report::exception& e) {
      r.fail(std::string(kPart) + "pilot", std::string("is not the pilot's figures: ") + e.what());
    }
  }
  const int slots = static_cast<int>(r.number("slots"));
  if (slots < 1 || slots > 4096) r.fail(std::string(kPart) + "slots", "must be in [1, 4096]");
  const std::string sides = r.text("models");
  if (sides != "spectral" && sides != "rgb" && sides != "spectral,rgb")
    r.fail(std::string(kPart) + "models", "'" + sides + "' is not spectral, rgb or spectral,rgb");
  const std::size_t n = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height);
  for (const std::string side : {"spectral", "rgb"}) {
    if (sides.find(side) == std::string::npos) continue;
    render::PartSums m;
    if (!models.empty()) {
      m = std::move(models.front());
      models.erase(models.begin());
    }
    m.plan.clear();
    m.bin_count = 0;
    m.model = side == "rgb" ? render::ColorModel::Rgb : render::ColorModel::Spectral;
    m.width = im.width;
    m.height = im.height;
    m.slots = slots;
    m.counters = r.counters("counters." + side);
    m.seconds = r.number("seconds." + side);
    const Report notes = r.json("notes." + side);
    if (!notes.is_array()) r.fail(std::string(kPart) + "notes." + side, "is not a JSON array");
    for (const auto& s : notes) m.plan.push_back(s.is_string() ? s.get<std::string>() : s.dump());
    if (data) {
      while (im.uint_channels.count(side + ".bin" + std::to_string(m.bin_count) + ".hi")) ++m.bin_count;
      // Every element is read below: sized, not zeroed.
      m.sum.resize(n * static_cast<std::size_t>(slots) * 3);
      m.taken.resize(n * static_cast<std::size_t>(slots));
      m.bins.resize(n * static_cast<std::size_t>(m.bin_count));
      for (int j = 0; j < slots; ++j) {
        const std::string u = side + ".u" + std::to_string(j);
        const auto& c = r.channel(u + ".n");
        for (std::size_t i = 0; i < n; ++i) m.taken[i * static_cast<std::size_t>(slots) + j] = c[i];
        for (int ch = 0; ch < 3; ++ch)
          get_double(r, u + "." + "XYZ"[ch], m.sum, static_cast<std::size_t>(slots) * 3,
                     static_cast<std::size_t>(j) * 3 + static_cast<std::size_t>(ch));
      }
      for (int b = 0; b < m.bin_count; ++b)
        get_double(r, side + ".bin" + std::to_string(b), m.bins, static_cast<std::size_t>(m.bin_count),
                   static_cast<std::size_t>(b));
    }
    p.models.push_back(std::move(m));
  }
  if (data && p.plan.rfind("adaptive", 0) == 0) p.need = get_need(r, 1 << 20);
}

void write_pilot(const std::string& path, const PilotFile& p, bool overwrite) {
  const render::AdaptivePlan& a = p.plan;
  io::ExrImage im;
  im.width = p.identity.at("width").get<int>();
  im.height = p.identity.at("height").get<int>();
  const std::string pre = kPilot;
  put_need(im, a.need);
  im.attributes[pre + "format"] = kPilotFormat;
  im.attributes[pre + "version"] = version();
  im.attributes[pre + "identity"] = p.identity.dump();
  im.attributes[pre + "request"] = p.request.dump();
  im.attributes[pre + "white"] = Report::array({a.white.X, a.white.Y, a.white.Z}).dump();
  im.attributes[pre + "pixelsAtMax"] = std::to_string(a.pixels_at_max);
  im.attributes[pre + "seconds"] = short_number(a.seconds);
  im.attributes[pre + "threads"] = std::to_string(a.threads);
  im.attributes[pre + "counters.spectral"] = counters_json(a.spectral).dump();
  im.attributes[pre + "counters.rgb"] = counters_json(a.rgb).dump();
  im.attributes[pre + "digest"] = content_digest(im, pre);
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(path, ec))
    throw InputError({"render", 0, "output"}, "'" + path + "' exists (`force` replaces it)");
  io::write_exr(path, im, true);
}

PilotFile read_pilot(const std::string& path) {
  const io::ExrImage im = io::read_exr(path);
  const Reader r{im, path, kPilot};
  const auto f = im.attributes.find(std::string(kPilot) + "format");
  if (f == im.attributes.end() || f->second != kPilotFormat)
    r.fail(std::string(kPilot) + "format", f == im.attributes.end()
                                               ? "missing: not a spectrad pilot plan (a render with `pilot` writes one)"
                                               : "'" + f->second + "' is not '" + kPilotFormat + "'");
  r.check_digest();
  PilotFile p;
  p.path = path;
  p.identity = r.json("identity");
  p.request = r.json("request");
  if (!p.identity.is_object() || !p.identity.contains("adaptive") || !p.identity.at("adaptive").is_object())
    r.fail(std::string(kPilot) + "identity", "is not an adaptive render's identity");
  render::AdaptivePlan& a = p.plan;
  try {
    const Report& ad = p.identity.at("adaptive");
    a.options.target_noise = ad.at("target_noise").get<double>();
    a.options.pilot_spp = ad.at("pilot_spp").get<int>();
    a.options.min_spp = ad.at("min_spp").get<int>();
    a.options.max_spp = ad.at("max_spp").get<int>();
    const Report w = r.json("white");
    a.white = XYZ{w.at(0).get<double>(), w.at(1).get<double>(), w.at(2).get<double>()};
  } catch (const Report::exception& e) {
    r.fail(std::string(kPilot) + "identity", std::string("is incomplete: ") + e.what());
  }
  a.need = get_need(r, a.options.max_spp);
  a.pixels_at_max = static_cast<long long>(r.number("pixelsAtMax"));
  a.seconds = r.number("seconds");
  a.threads = static_cast<int>(r.number("threads"));
  a.spectral = r.counters("counters.spectral");
  a.rgb = r.counters("counters.rgb");
  return p;
}

}  // namespace spectrad::api
