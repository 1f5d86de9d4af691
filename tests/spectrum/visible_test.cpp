// The visible range (spectrum/visible.h) is the range of the CIE tables the project embeds:
// the CIE 1931 2 deg and 1964 10 deg colour-matching functions (CIE 15:2004 Table T.4), whose
// first and last rows are 360 and 830 nm and are not zero.
#include <catch2/catch.hpp>

#include "spectrad/color/observer.h"
#include "spectrad/spectrum/visible.h"

using namespace spectrad;

TEST_CASE("the visible range is the CIE colour-matching tables' range", "[spectrum][visible]") {
  for (ObserverId id : {ObserverId::Cie1931_2, ObserverId::Cie1964_10}) {
    const Observer& o = observer(id);
    INFO(o.name);
    CHECK(o.min_nm() == kVisibleMinNm);
    CHECK(o.max_nm() == kVisibleMaxNm);
    CHECK(o.x(kVisibleMinNm) > 0.0);  // the tables end there, not the functions' support
    CHECK(o.y(kVisibleMaxNm) > 0.0);
  }
}
