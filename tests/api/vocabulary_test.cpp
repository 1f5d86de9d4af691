// The vocabularies (spectrad/vocabulary.h, api/vocabularies.h): every name and alias parses to
// a value whose name is the name again; names are unique across a vocabulary's names and
// aliases; an unknown name is refused with every choice listed; choice parameters accept the
// aliases; the scene reader takes its light types from the vocabulary.
#include <catch2/catch.hpp>

#include <set>

#include "spectrad/api/vocabularies.h"
#include "spectrad/color/observer.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/render/options.h"
#include "spectrad/scene/scene.h"

using namespace spectrad;

namespace {

template <class E>
void check_round_trip(const Vocabulary<E>& v) {
  const VocabularyInfo info = v.info();
  INFO(std::string(info.name));
  std::set<std::string> seen;
  for (const Entry<E>& e : v.entries()) {
    CHECK(std::string(v.name_of(v.parse(e.term.name, "test", "field"))) == std::string(e.term.name));
    CHECK(seen.insert(std::string(e.term.name)).second);
    CHECK(!e.term.description.empty());
  }
  for (const Entry<E>& e : v.entries()) {
    for (std::string_view a : e.term.alias_list()) {
      const std::string alias(a);
      CHECK(v.parse(alias, "test", "field") == e.value);
      CHECK(seen.insert(alias).second);  // no alias shadows another name
    }
  }
  try {
    v.parse("no-such-name", "test", "field");
    FAIL("accepted an unknown name");
  } catch (const InputError& e) {
    CHECK(e.where().field == "field");
    for (const Entry<E>& x : v.entries()) CHECK(e.reason().find(std::string(x.term.name)) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("vocabularies: names and aliases round-trip, unknown names list every choice", "[api][vocabulary]") {
  check_round_trip(observer_names());
  check_round_trip(integrators::method_names());
  check_round_trip(render::sampler_names());
  check_round_trip(render::wavelength_density_names());
  check_round_trip(render::color_model_names());
  check_round_trip(scene::light_type_names());
  // The listing holds every vocabulary once, each non-empty.
  std::set<std::string> names;
  for (const VocabularyInfo& v : api::vocabularies()) {
    CHECK(names.insert(std::string(v.name)).second);
    CHECK(!v.terms.empty());
    CHECK(!v.description.empty());
  }
  for (const char* n : {"light", "albedo-method", "sampler", "wavelength-density", "rgb-space", "observer", "spectrum",
                        "encoding", "brdf"})
    CHECK(names.count(n) == 1);
  CHECK_THROWS_AS(api::vocabulary("no-such-vocabulary"), InputError);
}

TEST_CASE("vocabularies: the old names of the parsers still parse", "[api][vocabulary]") {
  // Spellings users' scripts and scene files have (CHANGELOG.md: kept).
  CHECK(parse_observer("2") == ObserverId::Cie1931_2);
  CHECK(parse_observer("cie1964") == ObserverId::Cie1964_10);
  CHECK(integrators::parse_method("qmc-halton") == integrators::Method::QmcHalton);
  CHECK(render::parse_sampler("zsobol") == numeric::SamplerKind::ZSobol);
}

TEST_CASE("vocabularies: a choice parameter takes the vocabulary's names and aliases", "[api][vocabulary]") {
  const api::ParamSpec p = api::choice_param("observer", observer_names(), "observer", ObserverId::Cie1931_2);
  CHECK(p.choices.size() == 4);
  CHECK(p.choices[api::check_choice(p, "10", "job")] == "cie1964-10");
  CHECK(p.choices[api::check_choice(p, "cie2015-2", "job")] == "cie2015-2");
  CHECK_THROWS_AS(api::check_choice(p, "cie1999", "job"), InputError);
  CHECK(std::get<std::string>(p.default_value) == "cie1931-2");
}

TEST_CASE("vocabularies: the scene reader refuses an unknown light type with the list", "[api][vocabulary][scene]") {
  const std::string text = R"({"camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0]},
    "materials": [{"name": "m", "type": "lambert", "albedo": 0.5}],
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}],
    "lights": [{"type": "laser", "position": [0, 0, 5], "intensity": 1}]})";
  try {
    scene::parse_scene(text, "test.json");
    FAIL("accepted a light of type laser");
  } catch (const InputError& e) {
    CHECK(e.where().field == "lights[0].type");
    for (const char* k : {"point", "spot", "directional", "environment"})
      CHECK(e.reason().find(k) != std::string::npos);
  }
}
