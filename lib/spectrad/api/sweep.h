#pragma once
// A job run over a grid of its numeric parameters (the command line's `spectrad sweep`, Python's
// spectrad.sweep): every point of the grid is one run of the job with the axes' values, the
// first axis varying slowest; each run's scalar report fields make a row. Values travel as
// doubles: an axis named like a parameter gives it the value itself; an axis whose {NAME} stands
// in a text argument ("0,0,{d}") has it written there with the shortest text that reads back to
// the same double.
#include <string>
#include <vector>

#include "spectrad/api/job.h"
#include "spectrad/render/shard.h"

namespace spectrad::api {

struct SweepAxis {
  std::string name;            ///< a parameter's name (Python's or the command line's spelling), or a {NAME} mark
  std::vector<double> values;  ///< finite
};

/// "NAME=START:STOP:N" (N values evenly spaced from START to STOP; N = 1: START; N <= 100000)
/// or "NAME=v1,v2,..." (InputError naming the field "axis" otherwise).
SweepAxis parse_sweep_axis(const std::string& text);

/// N values evenly spaced from start to stop (N = 1: start); the one rule of both spellings.
std::vector<double> sweep_values(double start, double stop, long n);

struct SweepRequest {
  std::string job;              ///< the job's name ("optics fresnel")
  std::vector<SweepAxis> axes;  ///< at least one; at most 100000 points in all
  Args args;                    ///< the job's other arguments (text may hold {NAME} marks)
  /// Shard K of N of the grid (issue 29): the points [P K / N, P (K + 1) / N) of the P in grid
  /// order (render/shard.h's ranges); 0/1 is the whole grid.
  render::Shard shard;
};

/// Runs the grid. The report: job, axes [names], fields (the report fields in the order first
/// seen), rows [{<axis>: value, ..., <field>: value, ...}] (scalars only; an axis's own name is
/// not overwritten). A point the job refuses ends the sweep: InputError as the job raised it, its
/// reason prefixed with the point ("at angle-deg=120: ...").
/// A shard's report adds shard ("K/N"), points (the grid's), identity (the version, the job, the
/// axes' values and the arguments: what its fellow shards must share) and each row's point (its
/// index in grid order): merge_sweeps joins such reports.
Report sweep(const SweepRequest& q, const RunContext& context = {});

/// The shards of one sweep joined in grid order: the report the whole sweep gives (job, axes,
/// fields, rows). `parts` are (name, shard report) pairs, any order; InputError naming the part
/// and its field when one is of another sweep (identity), of another shard count, repeated, or
/// not a shard report, or when a shard is missing (field "parts").
Report merge_sweeps(const std::vector<std::pair<std::string, Report>>& parts);

}  // namespace spectrad::api
