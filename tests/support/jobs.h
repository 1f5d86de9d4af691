#pragma once
// Helpers of the request layer's tests (tests/api/): run a job by name, and the field and reason
// of an InputError a call must raise.
#include <catch2/catch.hpp>

#include <string>
#include <utility>

#include "spectrad/api/job.h"
#include "spectrad/error.h"

namespace spectrad::test {

inline api::Report run_job(const char* job, const api::Args& args) { return api::job(job).run(args); }
inline api::Report run(const char* job, const api::Args& args) { return run_job(job, args); }

/// (field, reason) of the InputError `f` raises; a test failure if it raises none.
template <class F>
std::pair<std::string, std::string> refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.where().field, e.reason()};
  }
  FAIL("no InputError");
  return {};
}

/// The field the job refuses `args` with.
inline std::string refused_field(const char* job, const api::Args& args) {
  return refusal([&] { run_job(job, args); }).first;
}

}  // namespace spectrad::test
