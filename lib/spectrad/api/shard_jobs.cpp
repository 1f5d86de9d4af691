// Sharded renders (issue 29): `spectrad render --shard K/N` and `--pilot`, and `spectrad merge`
// (api/shard_jobs.h; the files are api/part_file.h's, the sampling render/shard.h's).
#include "spectrad/api/shard_jobs.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "spectrad/api/detail/render_steps.h"
#include "spectrad/api/part_file.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"

namespace spectrad::api {
namespace {

constexpr const char* kRender = "render";
constexpr const char* kMerge = "merge";
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

[[noreturn]] void refuse(const char* job, const char* field, const std::string& why) {
  throw InputError({job, 0, field}, why);
}

int hardware_threads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string default_stem(const RenderRequest& q) {
  return q.scene        ? std::filesystem::path(*q.scene).stem().string()
         : q.scene_json ? "spectrad-scene"
                        : "spectrad-default";
}

std::string output_of(const RenderRequest& q, const RenderOutputRequest& o, const std::string& suffix) {
  std::string path = o.output ? *o.output : default_stem(q) + suffix;
  if (std::filesystem::path(path).extension() != ".exr") refuse(kRender, "output", "'" + path + "' must end in .exr");
  std::error_code ec;
  if (!o.force && std::filesystem::exists(path, ec))
    refuse(kRender, "output", "'" + path + "' exists (`force` replaces it)");
  return path;
}

// The pixel's units in a shard: each taken count against the shard's range (a part holding
// other counts is refused, naming the channel and pixel).
void check_part_counts(const PartFile& p, const render::SamplePlan& plan) {
  // A pixel's shares depend on its count alone: each count's once.
  std::map<int, std::vector<int>> share_of;
  std::vector<render::Unit> units;
  const auto shares = [&](std::size_t i, int slots) -> const std::vector<int>& {
    const int count = plan.need.empty() ? plan.spp : plan.need[i];
    auto it = share_of.find(count);
    if (it != share_of.end()) return it->second;
    units.clear();
    plan.units(i, units);
    if (static_cast<int>(units.size()) > slots)
      throw InputError({p.path, 0, "spectrad.part.slots"}, "has " + std::to_string(slots) +
                                                               " unit slots where the plan's " + std::to_string(count) +
                                                               " samples need " + std::to_string(units.size()));
    std::vector<int> w(static_cast<std::size_t>(slots), 0);
    for (std::size_t j = 0; j < units.size(); ++j) w[j] = p.shard.share(units[j].size);
    return share_of.emplace(count, std::move(w)).first->second;
  };
  for (const render::PartSums& m : p.models) {
    const std::string side = m.model == render::ColorModel::Rgb ? "rgb" : "spectral";
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(m.width) + x;
        const std::vector<int>& want_of = shares(i, m.slots);
        for (int j = 0; j < m.slots; ++j) {
          const int want = want_of[static_cast<std::size_t>(j)];
          const std::uint32_t got = m.taken[i * static_cast<std::size_t>(m.slots) + static_cast<std::size_t>(j)];
          if (got != static_cast<std::uint32_t>(want))
            throw InputError({p.path, 0, side + ".u" + std::to_string(j) + ".n"},
                             "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") has " + std::to_string(got) +
                                 " samples where shard(s) " + p.shard.text() + " of the plan take " +
                                 std::to_string(want));
        }
      }
  }
}

render::SamplePlan plan_of(const RenderResult& r, const std::vector<int>& need) {
  render::SamplePlan sp;
  if (r.adaptive) {
    sp.need = need;
    sp.pilot_spp = r.adaptive->pilot_spp;
  } else {
    sp.spp = r.options.spp;
  }
  return sp;
}

}  // namespace

Report render_part(const Bound& b, const RenderRequest& q, const RunContext& context) {
  const bool pilot = b.flag("pilot");
  const std::optional<std::string> shard_text = b.text("shard"), plan_file = b.text("sample_plan");
  if (pilot && shard_text) refuse(kRender, "pilot", "writes the plan that the shards read: not with `shard`");
  if (plan_file && !shard_text) refuse(kRender, "sample_plan", "is read by a shard: give `shard` too");
  const render::Shard shard = shard_text ? render::parse_shard(*shard_text, kRender, "shard") : render::Shard{};
  if (q.overrides.images && !q.overrides.images->empty())
    refuse(kRender, shard_text ? "shard" : "pilot",
           "needs the scene's textures as files (a merge reloads the scene from its files; arrays in memory do not "
           "travel)");
  const RenderOutputRequest o = render_output_request(b);
  detail::RenderSteps steps;
  steps.cancel = context.cancel;
  RenderResult r = detail::prepare_render(q, steps);
  if (r.adaptive && r.adaptive->time_limit_s > 0.0)
    refuse(kRender, "time_limit",
           "makes a render's samples depend on its clock: a sharded or piloted render has none (give `time_limit` 0)");
  const Report identity = render_identity(q, r.scene, r.options, r.adaptive);
  std::vector<render::RenderOptions> models = detail::model_options(q, r);
  for (auto& m : models) m.cancel = context.cancel;
  models[0].progress = detail::stage_progress(context, pilot ? "pilot" : detail::stage_name(q));
  const auto t0 = Clock::now();
  if (pilot) {
    if (!r.adaptive) refuse(kRender, "pilot", "is the first step of adaptive sampling: give `target_noise`");
    const std::string path = output_of(q, o, "-pilot.exr");
    PilotFile pf{path, identity, request_json(q), {}};
    pf.plan = render::adaptive_plan(r.scene, models[0], models[1], *r.adaptive);
    write_pilot(path, pf, o.force);
    double mean = 0;
    int most = 0;
    for (int k : pf.plan.need) {
      mean += k;
      most = std::max(most, k);
    }
    mean /= static_cast<double>(std::max<std::size_t>(1, pf.plan.need.size()));
    return {{"pilot", path},
            {"scene", r.scene.source},
            {"width", r.scene.camera.width},
            {"height", r.scene.camera.height},
            {"target_noise", r.adaptive->target_noise},
            {"planned_spp", {{"mean", mean}, {"max", most}}},
            {"pixels_at_max_spp", pf.plan.pixels_at_max},
            {"counters", {{"spectral", counters_json(pf.plan.spectral)}, {"rgb", counters_json(pf.plan.rgb)}}},
            {"timing_s", {{"total", since(t0)}}}};
  }
  const std::string path =
      output_of(q, o, "-part-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".exr");
  std::vector<int> need;
  Report pilot_info = nullptr;
  if (r.adaptive) {
    if (!plan_file)
      refuse(kRender, "sample_plan",
             "an adaptive sharded render takes each pixel's count from the pilot: render once with `pilot` (its "
             "`output` the plan), then every shard with `sample_plan` the plan");
    const PilotFile pf = read_pilot(*plan_file);
    if (const std::string d = identity_difference(identity, pf.identity, "the plan"); !d.empty())
      throw InputError({*plan_file, 0, "spectrad.pilot.identity"}, "is the plan of another render: " + d);
    need = pf.plan.need;
    pilot_info = {{"seconds", pf.plan.seconds},
                  {"pixels_at_max_spp", pf.plan.pixels_at_max},
                  {"counters", {{"spectral", counters_json(pf.plan.spectral)}, {"rgb", counters_json(pf.plan.rgb)}}}};
  } else if (plan_file) {
    refuse(kRender, "sample_plan", "applies to adaptive renders (`target_noise`) only");
  }
  const render::SamplePlan sp = plan_of(r, need);
  PartFile pf;
  pf.path = path;
  pf.identity = identity;
  pf.request = request_json(q);
  pf.shard = ShardSet::of(shard);
  pf.models = render::render_shard(r.scene, models, sp, shard);
  pf.need = need;
  pf.pilot_spp = sp.pilot_spp;
  pf.plan = plan_label(sp);
  pf.pilot = pilot_info;
  pf.seconds = since(t0);
  pf.threads = hardware_threads(r.options.threads);
  write_part(path, pf, o.force);
  render::Counters total;
  for (const auto& m : pf.models) total += m.counters;
  return {{"part", path},
          {"shard", render::to_string(shard)},
          {"scene", r.scene.source},
          {"width", r.scene.camera.width},
          {"height", r.scene.camera.height},
          {"plan", pf.plan},
          {"samples", total.samples},
          {"rays", total.rays},
          {"counters", counters_json(total)},
          {"timing_s", {{"total", pf.seconds}}}};
}

const std::vector<ParamSpec>& merge_params() {
  static const std::vector<ParamSpec> p = [] {
    ParamSpec parts =
        param("parts", Kind::Names, "", "the part files (each a shard of one render), every shard once, in any order");
    parts.required = parts.positional = true;
    std::vector<ParamSpec> out{parts};
    // The outputs' parameters are the render's own (one meaning, one check).
    for (const char* name : {"output", "force", "no_png", "delta_e_scale", "ocio_config"})
      out.push_back(find_param(render_params(), name));
    out.push_back(param("partial", Kind::Flag, "",
                        "pool the parts given (any shards of one render, each once) into one part for a later merge "
                        "(a tree of merges), not the render's files"));
    return out;
  }();
  return p;
}

namespace {

// The sample plan a part's identity and counts describe (its `plan` label must agree).
render::SamplePlan plan_from(const Report& identity, const std::vector<int>& need) {
  render::SamplePlan sp;
  if (identity.at("adaptive").is_null()) {
    sp.spp = identity.at("spp").get<int>();
  } else {
    sp.need = need;
    sp.pilot_spp = identity.at("adaptive").at("pilot_spp").get<int>();
  }
  return sp;
}

// The parts' headers checked against each other: one render, one shard count and plan, no shard
// twice; with `complete`, every shard. Returns the parts' indices in shard order.
std::vector<std::size_t> check_heads(const std::vector<PartFile>& heads, bool complete) {
  const PartFile& first = heads[0];
  std::vector<std::pair<std::pair<int, int>, std::size_t>> held;  // ([a, b), part)
  for (std::size_t k = 0; k < heads.size(); ++k) {
    const PartFile& h = heads[k];
    if (const std::string d = identity_difference(h.identity, first.identity, first.path); !d.empty())
      throw InputError({h.path, 0, "spectrad.part.identity"}, "is a part of another render: " + d);
    if (h.shard.count != first.shard.count)
      throw InputError({h.path, 0, "spectrad.part.shard"}, "is shard " + h.shard.text() + " where " + first.path +
                                                               " is of " + std::to_string(first.shard.count) +
                                                               " shards");
    if (h.plan != first.plan)
      throw InputError({h.path, 0, "spectrad.part.plan"},
                       "'" + h.plan + "' is another sample plan than " + first.path + "'s '" + first.plan + "'");
    for (const auto& r : h.shard.ranges) held.push_back({r, k});
  }
  std::sort(held.begin(), held.end());
  for (std::size_t i = 1; i < held.size(); ++i)
    if (held[i].first.first < held[i - 1].first.second) {
      const PartFile& a = heads[held[i - 1].second];
      const PartFile& b = heads[held[i].second];
      throw InputError({b.path, 0, "spectrad.part.shard"},
                       "shard " + std::to_string(held[i].first.first) + "/" + std::to_string(first.shard.count) +
                           " again (" + (&a == &b ? std::string("listed twice") : a.path + " holds it too") + ")");
    }
  if (complete) {
    std::string missing;
    int next = 0, have = 0;
    const auto gap = [&](int a, int b) {
      if (a < b && missing.size() < 200)
        missing += (missing.empty() ? "" : ", ") + std::to_string(a) + (b - a > 1 ? "-" + std::to_string(b - 1) : "");
    };
    for (const auto& [r, k] : held) {
      gap(next, r.first);
      next = r.second;
      have += r.second - r.first;
    }
    gap(next, first.shard.count);
    if (!missing.empty())
      throw InputError({kMerge, 0, "parts"}, "shard(s) " + missing + " of " + std::to_string(first.shard.count) +
                                                 " missing (" + std::to_string(have) + " given)");
  }
  // In shard order (each part by its first shard): the sums' association does not depend on the
  // order the parts are given in.
  std::vector<std::size_t> order(heads.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return heads[x].shard.first() < heads[y].shard.first(); });
  return order;
}

// The parts' data pooled, in shard order, each part checked (digest, plan, counts).
struct PooledParts {
  PartFile sum;  ///< models pooled; shard the union; seconds summed; threads the most
  render::SamplePlan plan;
  Report paths = Report::array();  ///< in the order pooled
  double seconds = 0;              ///< reading and pooling
};

PooledParts pool_parts(const std::vector<PartFile>& heads, const std::vector<std::size_t>& order,
                       const RunContext& context) {
  const auto t0 = Clock::now();
  PooledParts out;
  PartFile p;
  io::ExrImage scratch;
  for (const std::size_t k : order) {
    if (context.cancel && context.cancel->load()) throw render::Cancelled("merge cancelled; no output was written");
    read_part_into(heads[k].path, p, scratch, true);
    const render::SamplePlan plan = plan_from(p.identity, p.need);
    if (plan_label(plan) != p.plan)
      throw InputError({p.path, 0, "plan.need"}, "the counts are not those of the plan '" + p.plan + "'");
    check_part_counts(p, plan);
    if (out.paths.empty()) {
      out.sum = p;
      out.plan = plan;
    } else {
      for (std::size_t mi = 0; mi < out.sum.models.size(); ++mi) render::pool_into(out.sum.models[mi], p.models[mi]);
      out.sum.shard = out.sum.shard.joined(p.shard);
      out.sum.seconds += p.seconds;
      out.sum.threads = std::max(out.sum.threads, p.threads);
    }
    out.paths.push_back(p.path);
    if (context.progress) context.progress("merge", static_cast<int>(out.paths.size()), static_cast<int>(order.size()));
  }
  out.seconds = since(t0);
  return out;
}

std::vector<PartFile> read_heads(const std::vector<std::string>& parts) {
  if (parts.empty()) refuse(kMerge, "parts", "give the part files");
  std::vector<PartFile> heads;
  for (const std::string& path : parts) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) refuse(kMerge, "parts", "'" + path + "': no such file");
    heads.push_back(read_part(path, false));
  }
  return heads;
}

}  // namespace

RenderResult merge_parts(const MergeRequest& m, const RunContext& context,
                         const std::function<void(const RenderRequest&)>& ready) {
  const auto t0 = Clock::now();
  const std::vector<PartFile> heads = read_heads(m.parts);
  const std::vector<std::size_t> order = check_heads(heads, true);
  const PartFile& first = heads[0];
  const RenderRequest q = request_from_json(first.request, first.path);
  detail::RenderSteps steps;
  RenderResult r = detail::prepare_render(q, steps);
  if (const std::string d =
          identity_difference(render_identity(q, r.scene, r.options, r.adaptive), first.identity, "the parts");
      !d.empty())
    throw InputError({r.scene.source, 0, "scene"}, "is not what the parts were rendered from: " + d);
  if (ready) ready(q);
  PooledParts pooled = pool_parts(heads, order, context);
  const render::SamplePlan& plan = pooled.plan;
  const Report& pilot = pooled.sum.pilot;
  const double seconds = pooled.sum.seconds;
  const std::vector<render::RenderOptions> models = detail::model_options(q, r);
  render::Pooled done = render::finish_pooled(r.scene, pooled.sum.models, models, plan);
  std::optional<render::PairResult> pair;
  for (render::Image& im : done.images) im.threads_used = pooled.sum.threads;
  if (!pilot.is_null()) {  // the pilot's samples count in the render's, as in one process
    const Report& c = pilot.at("counters");
    done.images[0].counters += counters_from_json(c.at("spectral"));
    if (done.images.size() == 2) done.images[1].counters += counters_from_json(c.at("rgb"));
  }
  if (q.mode == RenderMode::Both) {
    pair.emplace();
    pair->spectral = std::move(done.images[0]);
    pair->rgb = std::move(done.images[1]);
    pair->cross = std::move(done.cross);
    if (r.adaptive) {
      pair->pilot_seconds = pilot.at("seconds").get<double>();
      pair->pixels_at_max = pilot.at("pixels_at_max_spp").get<long long>();
      pair->main_seconds = seconds;
      std::vector<render::Unit> units;
      for (std::size_t i = 0; i < plan.need.size(); ++i) {
        units.clear();
        plan.units(i, units);
        for (const auto& u : units) pair->rounds = std::max(pair->rounds, static_cast<int>(u.pass) - 1);
      }
    }
    r.spectral = std::move(pair->spectral);
    r.rgb = std::move(pair->rgb);
  } else {
    (q.mode == RenderMode::Rgb ? r.rgb : r.spectral) = std::move(done.images[0]);
  }
  detail::analyze_render(r, q, pair ? &*pair : nullptr, steps);
  r.report["merge"] = {
      {"shards", first.shard.count},
      {"parts", pooled.paths},
      {"timing_s", {{"render_summed", seconds}, {"read_and_pool", pooled.seconds}, {"total", since(t0)}}}};
  return r;
}

Report merge_partial(const MergeRequest& m, const std::string& output, bool force, const RunContext& context) {
  if (std::filesystem::path(output).extension() != ".exr")
    refuse(kMerge, "output", "'" + output + "' must end in .exr");
  std::error_code ec;
  if (!force && std::filesystem::exists(output, ec))
    refuse(kMerge, "output", "'" + output + "' exists (`force` replaces it)");
  const std::vector<PartFile> heads = read_heads(m.parts);
  const std::vector<std::size_t> order = check_heads(heads, false);
  PooledParts pooled = pool_parts(heads, order, context);
  pooled.sum.path = output;
  write_part(output, pooled.sum, force);
  return {{"part", output},
          {"shards", pooled.sum.shard.text()},
          {"parts", pooled.paths},
          {"timing_s", {{"read_and_pool", pooled.seconds}}}};
}

MergeRequest merge_request(const Bound& b) {
  MergeRequest m;
  m.parts = b.names("parts").value_or(std::vector<std::string>{});
  return m;
}

Job make_merge_job() {
  Job job{kMerge,
          "Merge the parts of a sharded render (render with `shard` K/N) into the render's EXR, PNGs and summary",
          merge_params(),
          {},
          // The parts of two shards (tests/support/jobs.h makes them; docs/distributed.md shows the steps).
          {{{"parts", std::vector<std::string>{"p0.exr", "p1.exr"}},
            {"output", std::string("merged.exr")},
            {"no_png", true}}}};
  job.run_in_context = [](const Bound& b, const RunContext& context) {
    const MergeRequest m = merge_request(b);
    const RenderOutputRequest o = render_output_request(b);
    if (b.flag("partial")) {
      if (!o.output) refuse(kMerge, "output", "a partial merge is a part: name it (`output`)");
      return merge_partial(m, *o.output, o.force, context);
    }
    std::vector<std::string> paths;
    RenderResult r = merge_parts(m, context, [&](const RenderRequest& q) {
      paths = render_output_paths(q, o);
      refuse_existing(paths, o.force);
    });
    write_render_outputs(r, o, paths, context);
    return r.report;
  };
  return job;
}

}  // namespace spectrad::api
