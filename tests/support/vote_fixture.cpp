#include "support/vote_fixture.hpp"

#include <fstream>

#include "lfview/image/image.hpp"
#include "lfview/image/image_io.hpp"
#include "support/run_command.hpp"

namespace lftest {

namespace {

void solid_png(const std::string& path, int w, int h, int r, int g, int b) {
  lf::Image im(w, h, 3, 8);
  for (int i = 0; i < w * h; ++i) {
    im.data8()[i * 3] = uint8_t(r);
    im.data8()[i * 3 + 1] = uint8_t(g);
    im.data8()[i * 3 + 2] = uint8_t(b);
  }
  lf::save_png(path, im);
}

}  // namespace

void write_session(const VoteFixture& f) {
  std::ofstream(f.session_path) << f.session.dump(2) << "\n";
}

nlohmann::json vote_fixture_json() {
  using nlohmann::json;
  auto image = [](const char* id, const char* algo, json params) {
    return json{{"id", id},
                {"path", std::string(id) + ".png"},
                {"content", "flat"},
                {"algorithm", algo},
                {"parameters", params}};
  };
  return {
      {"lfview_session", 1},
      {"name", "fixture"},
      {"seed", 42},
      {"presentation", {{"interstitial_ms", 500}}},
      {"images",
       {image("img-a", "ssp", {{"ps", 7}}), image("img-b", "sspb", {{"ps", 7}, {"ws", 9}}),
        image("img-c", "sspb", {{"ps", 9}, {"ws", 13}}), image("img-d", "dm", {{"alpha", 0.0625}}),
        image("img-e", "db", {{"alpha", 0.0625}, {"wsp", 2.0}})}},
      {"training", {{{"id", "train-1"}, {"a", "img-d"}, {"b", "img-a"}}}},
      {"tests",
       {{{"id", "t1"},
         {"title", "SSP vs SSPB"},
         {"pairs",
          {{{"id", "p1"}, {"a", "img-a"}, {"b", "img-b"}},
           {{"id", "p2"}, {"a", "img-a"}, {"b", "img-c"}}}},
         {"groups", {{"A", {"p1"}}, {"B", {"p2"}}}}},
        {{"id", "t2"}, {"pairs", {{{"id", "p3"}, {"a", "img-d"}, {"b", "img-e"}}}}}}},
      {"versions",
       {{{"version", 1}, {"groups", {{"t1", "A"}, {"t2", "A"}}}},
        {{"version", 2}, {"groups", {{"t1", "B"}, {"t2", "A"}}}}}},
  };
}

VoteFixture make_vote_fixture(const std::string& name, void (*edit)(nlohmann::json&)) {
  VoteFixture f;
  f.dir = scratch_dir(name);
  f.session_path = f.dir + "/session.json";
  f.votes_path = f.dir + "/session-votes.csv";
  solid_png(f.dir + "/img-a.png", 40, 30, 200, 40, 40);
  solid_png(f.dir + "/img-b.png", 40, 30, 40, 200, 40);
  solid_png(f.dir + "/img-c.png", 60, 30, 40, 40, 200);
  solid_png(f.dir + "/img-d.png", 40, 30, 220, 220, 40);
  solid_png(f.dir + "/img-e.png", 40, 30, 40, 220, 220);
  f.session = vote_fixture_json();
  if (edit) edit(f.session);
  write_session(f);
  return f;
}

std::string write_script(const VoteFixture& f, const std::string& name, const std::string& text) {
  const std::string path = f.dir + "/" + name;
  write_text(path, text);
  return path;
}

}  // namespace lftest
