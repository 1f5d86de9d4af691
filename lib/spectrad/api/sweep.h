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
};

/// Runs the grid. The report: job, axes [names], fields (the report fields in the order first
/// seen), rows [{<axis>: value, ..., <field>: value, ...}] (scalars only; an axis's own name is
/// not overwritten). A point the job refuses ends the sweep: InputError as the job raised it, its
/// reason prefixed with the point ("at angle-deg=120: ...").
Report sweep(const SweepRequest& q, const RunContext& context = {});

}  // namespace spectrad::api
