// pamor study score: the user study's answers -> scores.json, scores.md and a confusion matrix per
// method (study_score.hpp has the definitions; docs/study.md the protocol and the file formats).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "pamor/io/json.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "study_score.hpp"

namespace pamor::cli {
namespace {

constexpr std::uintmax_t kMaxAnswersBytes = 16u << 20;

std::string read_answers(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read (" + ec.message() + ")");
  if (size > kMaxAnswersBytes) throw Error(path + ": " + std::to_string(size) + " bytes, more than an answers file holds (16 MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json::Value number_or_null(double x) { return std::isfinite(x) ? json::Value::from_number(x) : json::Value(); }

json::Value scores_json(const study::Scores& s) {
  json::Value::Object o;
  o.emplace_back("trials", json::Value::from_number(double(s.trials)));
  o.emplace_back("top1", number_or_null(s.top1));
  o.emplace_back("top1_ci95", json::Value::from_array({number_or_null(s.top1_ci.first), number_or_null(s.top1_ci.second)}));
  o.emplace_back("top3", number_or_null(s.top3));
  o.emplace_back("top3_ci95", json::Value::from_array({number_or_null(s.top3_ci.first), number_or_null(s.top3_ci.second)}));
  o.emplace_back("kappa_w", number_or_null(s.kappa));
  o.emplace_back("miss_steps", number_or_null(s.miss_steps));
  o.emplace_back("naturalness_mean", number_or_null(s.naturalness_mean));
  o.emplace_back("naturalness_sd", number_or_null(s.naturalness_sd));
  json::Value::Array rows;
  for (const auto& row : s.confusion) {
    json::Value::Array r;
    for (double n : row) r.push_back(json::Value::from_number(n));
    rows.push_back(json::Value::from_array(std::move(r)));
  }
  o.emplace_back("confusion", json::Value::from_array(std::move(rows)));
  return json::Value::from_object(std::move(o));
}

std::string fixed(double x, int digits = 3) {
  if (!std::isfinite(x)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string md_row(const std::string& label, const study::Scores& s) {
  return "| " + label + " | " + std::to_string(s.trials) + " | " + fixed(s.top1) + " (" + fixed(s.top1_ci.first) + "–" +
         fixed(s.top1_ci.second) + ") | " + fixed(s.top3) + " (" + fixed(s.top3_ci.first) + "–" + fixed(s.top3_ci.second) +
         ") | " + fixed(s.kappa) + " | " + fixed(s.miss_steps, 2) + " | " + fixed(s.naturalness_mean, 2) + " ± " +
         fixed(s.naturalness_sd, 2) + " |\n";
}

const char* const kMdHeader =
    "| | trials | Top-1 (95 % CI) | Top-3 (95 % CI) | κw | miss steps | naturalness (mean ± sd) |\n|---|---|---|---|---|---|---|\n";

/// The confusion matrix of one method as an SVG: rows commanded, columns first picks, each cell
/// shaded by its share of the row and labelled with its count.
std::string confusion_svg(const std::string& method, const study::Scores& s) {
  constexpr int kCell = 44, kLeft = 96, kTop = 72;
  const int size = kLeft + kCell * int(study::kEmotions) + 16;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size << "\" height=\"" << size + 24
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string title = method;
  for (char& c : title)
    if (c == '<' || c == '>' || c == '&' || c == '"') c = '_';
  o << "<text x=\"" << kLeft << "\" y=\"16\" font-size=\"13\">" << title << ": commanded (rows) vs first pick (columns), "
    << s.trials << " trials</text>\n";
  for (std::size_t j = 0; j < study::kEmotions; ++j)
    o << "<text transform=\"translate(" << kLeft + kCell * int(j) + kCell / 2 << "," << kTop - 6 << ") rotate(-40)\">"
      << study::kEmotionNames[j] << "</text>\n";
  for (std::size_t i = 0; i < study::kEmotions; ++i) {
    double row = 0;
    for (double n : s.confusion[i]) row += n;
    o << "<text x=\"" << kLeft - 6 << "\" y=\"" << kTop + kCell * int(i) + kCell / 2 + 4 << "\" text-anchor=\"end\">"
      << study::kEmotionNames[i] << "</text>\n";
    for (std::size_t j = 0; j < study::kEmotions; ++j) {
      const double share = row > 0 ? s.confusion[i][j] / row : 0.0;
      const int shade = int(std::lround(255.0 * (1.0 - share)));
      o << "<rect x=\"" << kLeft + kCell * int(j) << "\" y=\"" << kTop + kCell * int(i) << "\" width=\"" << kCell << "\" height=\""
        << kCell << "\" fill=\"rgb(" << shade << "," << shade << ",255)\" stroke=\"#999\"/>\n";
      if (s.confusion[i][j] > 0)
        o << "<text x=\"" << kLeft + kCell * int(j) + kCell / 2 << "\" y=\"" << kTop + kCell * int(i) + kCell / 2 + 4
          << "\" text-anchor=\"middle\" fill=\"" << (share > 0.6 ? "white" : "black") << "\">" << s.confusion[i][j] << "</text>\n";
    }
  }
  o << "</svg>\n";
  return o.str();
}

/// A method name as a file name: letters, digits, '-', '_' and '.' kept, anything else '_'.
std::string file_stem(const std::string& method) {
  std::string out = method;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  if (out.front() == '.') out.front() = '_';
  return out;
}

void write_file(const std::string& path, const std::string& text) {
  AtomicFileWriter w(path);
  w.stream() << text;
  w.commit();
}

}  // namespace

int cmd_study(int argc, char** argv) {
  const Args args(argc, argv, command_spec("study"));
  const std::vector<std::string>& pos = args.positional();
  if (pos.empty() || pos[0] != "score") throw UsageError("expected 'pamor study score ANSWERS.json... --out DIR'");
  if (pos.size() < 2) throw UsageError("study score: no answers files given");
  const std::string out = args.str("--out");

  std::vector<study::Trial> trials;
  std::set<std::string> raters;
  for (std::size_t k = 1; k < pos.size(); ++k) {
    std::vector<study::Trial> t = study::parse_answers(read_answers(pos[k]), pos[k]);
    if (!raters.insert(t.front().rater).second) throw Error(pos[k] + ": rater " + t.front().rater + " has a second answers file");
    trials.insert(trials.end(), std::make_move_iterator(t.begin()), std::make_move_iterator(t.end()));
  }

  // Everything is computed before anything is written.
  const auto by_method = study::group_by(trials, [](const study::Trial& t) { return t.method; });
  json::Value::Object methods, by_emotion, by_rater;
  std::string md = "# User-study scores\n\n" + std::to_string(trials.size()) + (trials.size() == 1 ? " trial from " : " trials from ") +
                   std::to_string(raters.size()) + (raters.size() == 1 ? " rater" : " raters") + ". Chance: Top-1 0.125, Top-3 0.375, κw 0; a random wrong first pick is " +
                   fixed(study::kRandomMissSteps, 2) + " steps from the command.\n\n## Per method\n\n" + kMdHeader;
  std::vector<std::pair<std::string, std::string>> svgs;
  for (const auto& [method, group] : by_method) {
    const study::Scores s = study::score(group);
    methods.emplace_back(method, scores_json(s));
    md += md_row(method, s);
    svgs.emplace_back(file_stem(method), confusion_svg(method, s));
  }
  std::string md_emotion = "\n## Per method and commanded emotion\n\n" + std::string(kMdHeader);
  for (const auto& [method, group] : by_method) {
    json::Value::Object per;
    for (std::size_t e = 0; e < study::kEmotions; ++e) {
      std::vector<const study::Trial*> sel;
      for (const study::Trial* t : group)
        if (t->emotion == int(e)) sel.push_back(t);
      if (sel.empty()) continue;
      const study::Scores s = study::score(sel);
      per.emplace_back(study::kEmotionNames[e], scores_json(s));
      md_emotion += md_row(method + ", " + study::kEmotionNames[e], s);
    }
    by_emotion.emplace_back(method, json::Value::from_object(std::move(per)));
  }
  std::string md_rater = "\n## Per rater and method\n\n" + std::string(kMdHeader);
  for (const auto& [rater, group] : study::group_by(trials, [](const study::Trial& t) { return t.rater; })) {
    json::Value::Object per;
    std::map<std::string, std::vector<const study::Trial*>> m;
    for (const study::Trial* t : group) m[t->method].push_back(t);
    for (const auto& [method, sel] : m) {
      const study::Scores s = study::score(sel);
      per.emplace_back(method, scores_json(s));
      md_rater += md_row(rater + ", " + method, s);
    }
    by_rater.emplace_back(rater, json::Value::from_object(std::move(per)));
  }
  json::Value::Object doc;
  doc.emplace_back("format", json::Value::from_string("pamor-study-scores"));
  doc.emplace_back("version", json::Value::from_number(1));
  doc.emplace_back("raters", json::Value::from_number(double(raters.size())));
  doc.emplace_back("trials", json::Value::from_number(double(trials.size())));
  json::Value::Array names;
  for (const char* n : study::kEmotionNames) names.push_back(json::Value::from_string(n));
  doc.emplace_back("emotions", json::Value::from_array(std::move(names)));
  doc.emplace_back("methods", json::Value::from_object(std::move(methods)));
  doc.emplace_back("by_emotion", json::Value::from_object(std::move(by_emotion)));
  doc.emplace_back("by_rater", json::Value::from_object(std::move(by_rater)));
  const std::string scores = json::dump(json::Value::from_object(std::move(doc)), 1) + "\n";

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw Error(out + ": cannot create the folder (" + ec.message() + ")");
  write_file(out + "/scores.json", scores);
  write_file(out + "/scores.md", md + md_emotion + md_rater);
  for (const auto& [stem, svg] : svgs) write_file(out + "/confusion-" + stem + ".svg", svg);
  std::printf("pamor study: %zu trial(s), %zu rater(s), %zu method(s) -> %s/scores.json, scores.md, %zu confusion matrices\n",
              trials.size(), raters.size(), by_method.size(), out.c_str(), svgs.size());
  return 0;
}

}  // namespace pamor::cli
