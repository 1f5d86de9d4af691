#include <catch2/catch.hpp>

#include <new>
#include <stdexcept>

#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/param.h"
#include "spectrad/spectrum/sampled.h"

using namespace spectrad;

TEST_CASE("sampled wavelengths: an RGB set has channels, not wavelengths", "[spectrum][sampled]") {
  const SampledWavelengths rgb = SampledWavelengths::rgb();
  CHECK(rgb.is_rgb());
  CHECK(rgb.size() == 3);
  CHECK(rgb.weight(2) == 1.0);
  CHECK_THROWS_AS(rgb.nm(0), std::logic_error);
  CHECK_THROWS_AS(rgb.nm(), std::logic_error);
  SampledWavelengths r2 = rgb;
  CHECK_THROWS_AS(r2.terminate_secondary(), std::logic_error);
  CHECK_THROWS_AS(r2.add(550.0, 1.0), std::logic_error);

  const SampledWavelengths w = SampledWavelengths::at({450.0, 550.0, 650.0});
  CHECK_FALSE(w.is_rgb());
  CHECK(w.nm(1) == 550.0);
  CHECK(w.weight(0) == 1.0);
  CHECK(w.hero() == 0);
  CHECK_FALSE(w.has_lines());
}

TEST_CASE("sampled wavelengths: terminating the secondaries keeps one slot with N times the throughput",
          "[spectrum][sampled]") {
  // Hero sampling: N slots of weight 1 / (N p). Keeping one slot chosen uniformly with N
  // times its throughput leaves the expectation of sum_j w_j f_j unchanged.
  SampledWavelengths l;
  l.add(450.0, 0.25);
  l.add(550.0, 0.5);
  l.add(589.0, 1.0, true);  // a line slot
  CHECK(l.has_lines());
  CHECK(l.is_line(2));
  CHECK_FALSE(l.is_line(0));
  l.set_hero(1);
  CHECK_THROWS_AS(l.set_hero(3), std::logic_error);
  const SampledSpectrum keep = l.terminate_secondary();
  CHECK(keep[0] == 0.0);
  CHECK(keep[1] == 3.0);  // the number of slots
  CHECK(keep[2] == 0.0);
  // The estimator weights stay: what the path gathered before counts at every slot.
  CHECK(l.weight(0) == 0.25);
  CHECK(l.weight(1) == 0.5);
  CHECK(l.secondary_terminated());
  // A second termination changes nothing.
  CHECK((l.terminate_secondary() == 1.0).all());
}

TEST_CASE("params: each colour model evaluates only at its own kind of set", "[spectrum][param]") {
  const SampledWavelengths rgb = SampledWavelengths::rgb(), nm = SampledWavelengths::at({400.0, 600.0});
  const Param c(0.25);
  CHECK((c.at(rgb) == 0.25).all());
  CHECK((c.at(nm) == 0.25).all());
  const Param r = Param::rgb(Eigen::Vector3d(0.8, 0.2, 0.0));
  CHECK(r.at(rgb)[0] == 0.8);
  CHECK(r.at(rgb, 1) == 0.2);
  CHECK_THROWS_AS(r.at(nm), std::logic_error);
  CHECK_THROWS_AS(r.spectrum(), std::logic_error);
  const Param s(gaussian_spectrum(600.0, 20.0, 0.9));
  CHECK(s.at(nm)[1] == Approx(0.9));
  CHECK_THROWS_AS(s.at(rgb), std::logic_error);
  CHECK_THROWS_AS(s.at(rgb, 0), std::logic_error);
  CHECK_THROWS_AS(s.channels(), std::logic_error);
}

TEST_CASE("params: reductions are taken in the parameter's own model", "[spectrum][param]") {
  // The bug this type removes: an RGB parameter posing as a "spectrum" on 0..2 integrated
  // over 380-780 nm read 400 x the blue channel.
  const Param r = Param::rgb(Eigen::Vector3d(0.8, 0.2, 0.0));
  CHECK(r.mean() == Approx(1.0 / 3.0));
  CHECK_FALSE(r.is_zero());
  CHECK(Param::rgb(Eigen::Vector3d::Zero()).is_zero());
  CHECK(r.min() == 0.0);
  CHECK(r.max() == 0.8);
  // A spectrum's mean over 380-780 nm: a box of height 1 on [480, 580] has mean 100 / 400.
  const Spectrum box = Spectrum::analytic([](double x) { return x >= 480.0 && x < 580.0 ? 1.0 : 0.0; }, 300.0, 900.0,
                                          Extrapolation::Zero, {}, {480.0, 580.0});
  CHECK(Param(box).mean() == Approx(0.25).epsilon(1e-9));
  CHECK_FALSE(Param(box).is_zero());
  CHECK(Param(constant_spectrum(0.0)).is_zero());
  CHECK(Param(0.0).is_zero());
  CHECK(Param(0.4).mean() == 0.4);
  // TCS09's mean reflectance over 380-780 nm lies between its extremes.
  const Param t(resolve_spectrum("TCS09"));
  CHECK(t.mean() > t.min());
  CHECK(t.mean() < t.max());
}

TEST_CASE("spectral memo: values are the direct evaluation's, never another content's or set's", "[spectrum][param]") {
  // Against the spectrum evaluated directly (the memo only saves work): the first call, the
  // repeated call, a set changed by add() or clear(), a copy of the set, another parameter at
  // the same set, and a parameter rebuilt in the same storage.
  auto direct = [](const Spectrum& s, const SampledWavelengths& l) {
    SampledSpectrum v(static_cast<Eigen::Index>(l.size()));
    for (std::size_t i = 0; i < l.size(); ++i) v[static_cast<Eigen::Index>(i)] = s(l.nm(i));
    return v;
  };
  const Spectrum ga = gaussian_spectrum(500.0, 30.0, 0.9), gb = gaussian_spectrum(620.0, 20.0, 0.7);
  SampledWavelengths l = SampledWavelengths::at({450.0, 510.0, 600.0});
  const Param a(ga), b(gb);
  CHECK((a.at(l) == direct(ga, l)).all());
  CHECK((a.at(l) == direct(ga, l)).all());  // a hit
  CHECK((b.at(l) == direct(gb, l)).all());  // same set, other content
  const std::uint64_t id = l.id();
  l.add(700.0, 1.0);
  CHECK(l.id() != id);
  CHECK(a.at(l).size() == 4);
  CHECK((a.at(l) == direct(ga, l)).all());
  const SampledWavelengths copy = l;
  CHECK(copy.id() == l.id());
  CHECK((a.at(copy) == direct(ga, l)).all());
  l.clear();
  l.add(455.0, 1.0);
  CHECK((a.at(l) == direct(ga, l)).all());
  // A parameter destroyed and another built in its storage: a new content key, not the old
  // values.
  alignas(Param) unsigned char storage[sizeof(Param)];
  Param* slot = new (storage) Param(ga);
  const SampledSpectrum first = slot->at(l);
  slot->~Param();
  slot = new (storage) Param(gb);
  CHECK((slot->at(l) == direct(gb, l)).all());
  CHECK((slot->at(l) != first).any());
  slot->~Param();
  // Sets up to the memo's 32 inline slots are stored, larger ones evaluated each time: either
  // way the direct values, the second (possibly memoised) call included.
  for (int n : {16, 24, 32, 33, 48}) {
    SampledWavelengths w;
    for (int j = 0; j < n; ++j) w.add(380.0 + 400.0 * (j + 0.5) / n, 1.0);
    for (int rep = 0; rep < 2; ++rep) {
      CHECK((a.at(w) == direct(ga, w)).all());
      CHECK((b.at(w) == direct(gb, w)).all());
    }
  }
  // With the memo off, the same values.
  set_spectral_memo(false);
  CHECK((a.at(l) == direct(ga, l)).all());
  set_spectral_memo(true);
  CHECK(SampledWavelengths::rgb().id() == 0);
}
