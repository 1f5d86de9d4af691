#pragma once
// The files of a sharded render (issue 29; docs/distributed.md): a shard's part and an adaptive
// render's pilot plan, both OpenEXR, and the identity that ties them to one render.
//
// Identity: the resolved settings that decide the samples (size, mode, models, spp or the
// adaptive options, wavelengths, bounces, seed, wavelength range and density, sampler,
// dispersion, colour settings, spectral channels, the plan switch), the version, and the
// digest (io/digest.h) of the scene's text and of every file it read (scene::Scene::files);
// not the scene's path, which may differ between the machines that render the shards.
// Parts merge only when their identities are equal, and the merge recomputes it from the
// scene as it is then, so a scene edited between the shards and the merge is refused.
//
// A part (render/shard.h's PartSums per model): per pixel and unit slot j,
//   <side>.u<j>.n             UINT  samples taken (of the unit's planned size)
//   <side>.u<j>.<X|Y|Z>.hi/lo  UINT  the sum's double, its high and low 32-bit words (exact;
//                                    X, Y, Z are the RGB model's R, G, B channel sums there)
//   <side>.bin<b>.hi/lo       UINT  the spectral bins' sums (--spectral-channels)
//   plan.need                 UINT  adaptive: each pixel's planned count
// with <side> "spectral" (the spectral or bands model) or "rgb", and string attributes
// spectrad.part.{format, version, identity, request, shard, plan, seconds, threads,
// counters.<side>, notes.<side>, digest}; digest is that of every channel's words in name
// order and of the other attributes, so a corrupted part is refused, named.
// A pilot plan: plan.need, and spectrad.pilot.{format, version, identity, request, white,
// pixelsAtMax, seconds, threads, counters.<side>, digest}.
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/api/render_job.h"
#include "spectrad/io/exr.h"
#include "spectrad/render/adaptive.h"
#include "spectrad/render/shard.h"

namespace spectrad::api {

/// The render's identity (header comment) as a JSON object with keys in a fixed order.
Report render_identity(const RenderRequest& q, const scene::Scene& sc, const render::RenderOptions& ro,
                       const std::optional<render::AdaptiveOptions>& adaptive);
/// The digest of the scene's text (the file, scene_json or the built-in), every file it read
/// and the in-memory images, 16 hex digits.
std::string scene_digest(const RenderRequest& q, const scene::Scene& sc);

/// The request as JSON (every field but threads; the scene file's path made absolute), and back.
Report request_json(const RenderRequest& q);
RenderRequest request_from_json(const Report& j, const std::string& where);

/// The shards a part holds: one (a shard's own part) or several pooled (a merge with `partial`,
/// for a tree of merges). Text: "K/N", or the shards' indices and inclusive ranges "0-3,7/N".
struct ShardSet {
  int count = 1;                            ///< N
  std::vector<std::pair<int, int>> ranges;  ///< disjoint [a, b), sorted
  static ShardSet of(const render::Shard& s) { return {s.count, {{s.index, s.index + 1}}}; }
  std::string text() const;
  int size() const;  ///< shards held
  int first() const { return ranges.empty() ? 0 : ranges.front().first; }
  /// The samples of a unit of `size` the shards hold: sum over [a, b) of floor(size b / N) -
  /// floor(size a / N) (render/shard.h's ranges, telescoped).
  int share(int size) const;
  /// The union with `o` (disjoint: the caller checks).
  ShardSet joined(const ShardSet& o) const;
};
/// "K/N" or "a-b,c,.../N" (0 <= indices < N <= 2^20, ascending, disjoint); InputError (where, field).
ShardSet parse_shard_set(std::string_view text, const std::string& where, const std::string& field);

// (bugprone-exception-escape: the implicit moves hold nlohmann::json values, whose destruction may
// allocate in the library's iterative destroy; a failed allocation there ends the program anyway.)
struct PartFile {  // NOLINT(bugprone-exception-escape)
  std::string path;
  Report identity;
  Report request;  ///< request_json of the render
  ShardSet shard;
  std::vector<render::PartSums> models;  ///< the spectral side first when both
  std::vector<int> need;                 ///< adaptive: the plan's counts (empty: fixed)
  int pilot_spp = 0;                     ///< adaptive: the plan's round base
  std::string plan;                      ///< "fixed <spp>" or "adaptive <digest of need>"
  double seconds = 0;                    ///< the shard's wall-clock render time
  int threads = 0;
  /// Adaptive: the pilot's figures the report gives ({seconds, pixels_at_max_spp, counters
  /// {spectral, rgb}}), copied from the plan; null for a fixed count.
  Report pilot;
};
/// Writes atomically (a temporary and a rename); InputError naming "output" when the file exists
/// and not `overwrite`.
void write_part(const std::string& path, const PartFile& part, bool overwrite);
/// Reads and checks a part (format, version, every attribute and channel, the digest):
/// InputError naming the file and the attribute or channel otherwise. `data` false: the
/// attributes only (the channels are neither read nor checked).
PartFile read_part(const std::string& path, bool data = true);
/// The same into `part`, reusing its sums' storage and `scratch`'s (parts read in turn).
void read_part_into(const std::string& path, PartFile& part, io::ExrImage& scratch, bool data = true);

struct PilotFile {  // NOLINT(bugprone-exception-escape): as PartFile
  std::string path;
  Report identity;
  Report request;
  render::AdaptivePlan plan;
};
void write_pilot(const std::string& path, const PilotFile& pilot, bool overwrite);
PilotFile read_pilot(const std::string& path);

/// The plan's label in parts ("fixed 64", "adaptive 0123456789abcdef").
std::string plan_label(const render::SamplePlan& plan);

/// A render's counters as the parts record them ({nan, inf, zero_pdf, samples, rays}), and back
/// (Report::exception for a missing key).
Report counters_json(const render::Counters& c);
render::Counters counters_from_json(const Report& j);

/// The first key whose value differs between two identities, as "key is A where B has C"; empty
/// when they are equal.
std::string identity_difference(const Report& a, const Report& b, const std::string& b_name);

}  // namespace spectrad::api
