#pragma once
// Sharded renders (issue 29; docs/distributed.md): the render job's `shard`, `pilot` and
// `sample_plan` (render_part), and the merge job (spectrad merge; Python spectrad.merge).
//
//   spectrad render SCENE --shard K/N [-o part.exr]   shard K of N of the render's samples: a
//                                                     part file (api/part_file.h), nothing else
//   spectrad render SCENE --target-noise E --pilot -o plan.exr
//                                                     adaptive: the pilot alone, its counts
//   spectrad render SCENE --target-noise E --shard K/N --sample-plan plan.exr
//   spectrad merge PARTS... [-o OUT.exr]              every shard once: the render's EXR, PNGs
//                                                     and summary, as one process writes them
// A part is refused, named with its attribute or channel, when it is of another render (the
// identity), of another shard count or sample plan, repeated, corrupted (the digest) or holds
// other sample counts than its shard's; a missing shard is named. Nothing is written then.
#include <functional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/api/render_job.h"

namespace spectrad::api {

/// The render job with `shard` or `pilot` given: a part or a pilot plan (the report names it).
Report render_part(const Bound& b, const RenderRequest& q, const RunContext& context);

struct MergeRequest {
  std::vector<std::string> parts;
};
/// The parts pooled and the render's images, comparison and report made from them as
/// render_scene makes them (the report adds `merge`: shards, parts in shard order, the shards'
/// summed render time, read-and-pool time). `ready(q)` runs once the parts' headers are checked
/// and the scene loaded, before the data are read (the job checks its outputs there).
RenderResult merge_parts(const MergeRequest& m, const RunContext& context = {},
                         const std::function<void(const RenderRequest&)>& ready = {});
/// The parts (any shards of one render, each once) pooled into one part at `output` (the merge
/// job's `partial`: a level of a tree of merges); its shard attribute lists the shards it holds.
/// The report: part, shards, parts (in the order pooled), timing_s.
Report merge_partial(const MergeRequest& m, const std::string& output, bool force, const RunContext& context = {});
MergeRequest merge_request(const Bound& b);
const std::vector<ParamSpec>& merge_params();

}  // namespace spectrad::api
