#include "control/gp/gp_model_io.h"

#include <charconv>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <system_error>
#include <vector>

#include "control/gp/gp_error.h"

namespace auvsim {
namespace {

constexpr const char* kMagic = "auvsim-gp-model";
constexpr int kVersion = 1;

std::string FormatDouble(double value) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void WriteRow(std::ostream& out, const char* keyword, const Eigen::VectorXd& values) {
  out << keyword;
  for (Eigen::Index i = 0; i < values.size(); ++i) out << ' ' << FormatDouble(values(i));
  out << '\n';
}

// Reads the file line by line, each line split into whitespace-separated tokens.
class TokenLines {
 public:
  TokenLines(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  // The next line's tokens; throws when the stream ends (a truncated file).
  std::vector<std::string> Next(const std::string& expected) {
    std::string line;
    if (!std::getline(in_, line)) {
      Fail("file ends early (truncated?) where " + expected + " was expected", false);
    }
    ++line_number_;
    std::istringstream tokens(line);
    std::vector<std::string> result;
    for (std::string token; tokens >> token;) result.push_back(token);
    return result;
  }
  // Next line, which must start with `keyword` and hold exactly `count` values after it.
  std::vector<std::string> Keyword(const std::string& keyword, std::size_t count) {
    std::vector<std::string> tokens = Next("'" + keyword + "'");
    if (tokens.empty() || tokens[0] != keyword) {
      Fail("expected '" + keyword + "', got '" + (tokens.empty() ? "" : tokens[0]) + "'");
    }
    if (tokens.size() != count + 1) {
      Fail("'" + keyword + "' needs " + std::to_string(count) + " values, got " +
           std::to_string(tokens.size() - 1));
    }
    tokens.erase(tokens.begin());
    return tokens;
  }
  double Number(const std::string& token) {
    double value = 0.0;
    const char* end = token.data() + token.size();
    const std::from_chars_result result = std::from_chars(token.data(), end, value);
    if (result.ec != std::errc() || result.ptr != end) Fail("'" + token + "' is not a number");
    return value;
  }
  long Count(const std::string& token, long max) {
    long value = 0;
    const char* end = token.data() + token.size();
    const std::from_chars_result result = std::from_chars(token.data(), end, value);
    if (result.ec != std::errc() || result.ptr != end || value < 0 || value > max) {
      Fail("'" + token + "' is not a count in [0, " + std::to_string(max) + "]");
    }
    return value;
  }
  Eigen::VectorXd Numbers(const std::vector<std::string>& tokens, std::size_t first = 0) {
    Eigen::VectorXd values(static_cast<Eigen::Index>(tokens.size() - first));
    for (std::size_t i = first; i < tokens.size(); ++i) {
      values(static_cast<Eigen::Index>(i - first)) = Number(tokens[i]);
    }
    return values;
  }
  [[noreturn]] void Fail(const std::string& what, bool with_line = true) const {
    std::ostringstream message;
    message << "model file '" << source_ << "'";
    if (with_line) message << " line " << line_number_;
    message << ": " << what;
    throw GpError(message.str());
  }

 private:
  std::istream& in_;
  std::string source_;
  int line_number_ = 0;
};

// "inputs <count> <names...>"
std::vector<std::string> ReadNames(TokenLines* lines, const std::string& keyword) {
  std::vector<std::string> tokens = lines->Next("'" + keyword + "'");
  if (tokens.size() < 2 || tokens[0] != keyword) {
    lines->Fail("expected '" + keyword + " <count> <names...>'");
  }
  const long count = lines->Count(tokens[1], GpModel::kMaxInputs * 1024L);
  if (static_cast<long>(tokens.size()) != count + 2) {
    lines->Fail("'" + keyword + "' announces " + std::to_string(count) + " names, got " +
                std::to_string(tokens.size() - 2));
  }
  return std::vector<std::string>(tokens.begin() + 2, tokens.end());
}

}  // namespace

void WriteGpModel(const GpModel& model, std::ostream& out) {
  const GpModelData& data = model.data();
  const auto d = data.input_names.size();
  out << kMagic << ' ' << kVersion << '\n';
  out << "approximation " << (data.approximation == GpApproximation::kExact ? "exact" : "fitc")
      << '\n';
  out << "inputs " << d;
  for (const std::string& name : data.input_names) out << ' ' << name;
  out << "\noutputs " << data.output_names.size();
  for (const std::string& name : data.output_names) out << ' ' << name;
  out << '\n';
  WriteRow(out, "input_mean", data.input_scaling.mean);
  WriteRow(out, "input_scale", data.input_scaling.scale);
  WriteRow(out, "output_mean", data.output_scaling.mean);
  WriteRow(out, "output_scale", data.output_scaling.scale);
  out << "jitter " << FormatDouble(data.jitter.initial_relative) << ' '
      << FormatDouble(data.jitter.max_relative) << '\n';
  for (std::size_t o = 0; o < data.hyperparameters.size(); ++o) {
    const SeArdHyperparameters& h = data.hyperparameters[o];
    out << "hyperparameters " << o << ' ' << FormatDouble(h.signal_std);
    for (Eigen::Index j = 0; j < h.lengthscales.size(); ++j) {
      out << ' ' << FormatDouble(h.lengthscales(j));
    }
    out << ' ' << FormatDouble(h.noise_std) << '\n';
  }
  out << "training_points " << data.training_inputs.rows() << '\n';
  for (Eigen::Index i = 0; i < data.training_inputs.rows(); ++i) {
    for (Eigen::Index j = 0; j < data.training_inputs.cols(); ++j) {
      out << (j == 0 ? "" : " ") << FormatDouble(data.training_inputs(i, j));
    }
    for (Eigen::Index j = 0; j < data.training_outputs.cols(); ++j) {
      out << ' ' << FormatDouble(data.training_outputs(i, j));
    }
    out << '\n';
  }
  out << "inducing_points " << data.inducing_inputs.rows() << '\n';
  for (Eigen::Index i = 0; i < data.inducing_inputs.rows(); ++i) {
    for (Eigen::Index j = 0; j < data.inducing_inputs.cols(); ++j) {
      out << (j == 0 ? "" : " ") << FormatDouble(data.inducing_inputs(i, j));
    }
    out << '\n';
  }
  out << "end\n";
}

GpModel ReadGpModel(std::istream& in, const std::string& source) {
  TokenLines lines(in, source);
  const std::vector<std::string> header = lines.Next("the header");
  if (header.size() != 2 || header[0] != kMagic) {
    lines.Fail(std::string("not an auvsim GP model (expected '") + kMagic + " <version>')");
  }
  const long version = lines.Count(header[1], 1000000);
  if (version != kVersion) {
    lines.Fail("unsupported version " + std::to_string(version) + " (this build reads " +
               std::to_string(kVersion) + ")");
  }
  GpModelData data;
  const std::string approximation = lines.Keyword("approximation", 1)[0];
  if (approximation == "exact") {
    data.approximation = GpApproximation::kExact;
  } else if (approximation == "fitc") {
    data.approximation = GpApproximation::kFitc;
  } else {
    lines.Fail("approximation must be 'exact' or 'fitc', got '" + approximation + "'");
  }
  data.input_names = ReadNames(&lines, "inputs");
  data.output_names = ReadNames(&lines, "outputs");
  const std::size_t d = data.input_names.size();
  const std::size_t m = data.output_names.size();
  data.input_scaling.mean = lines.Numbers(lines.Keyword("input_mean", d));
  data.input_scaling.scale = lines.Numbers(lines.Keyword("input_scale", d));
  data.output_scaling.mean = lines.Numbers(lines.Keyword("output_mean", m));
  data.output_scaling.scale = lines.Numbers(lines.Keyword("output_scale", m));
  const Eigen::VectorXd jitter = lines.Numbers(lines.Keyword("jitter", 2));
  data.jitter.initial_relative = jitter(0);
  data.jitter.max_relative = jitter(1);
  for (std::size_t o = 0; o < m; ++o) {
    const std::vector<std::string> tokens = lines.Keyword("hyperparameters", d + 3);
    if (lines.Count(tokens[0], 1L << 30) != static_cast<long>(o)) {
      lines.Fail("hyperparameters out of order: expected output " + std::to_string(o));
    }
    const Eigen::VectorXd values = lines.Numbers(tokens, 1);
    SeArdHyperparameters hyper;
    hyper.signal_std = values(0);
    hyper.lengthscales = values.segment(1, static_cast<Eigen::Index>(d));
    hyper.noise_std = values(static_cast<Eigen::Index>(d) + 1);
    data.hyperparameters.push_back(hyper);
  }
  const long n = lines.Count(lines.Keyword("training_points", 1)[0], 100000000L);
  data.training_inputs.resize(n, static_cast<Eigen::Index>(d));
  data.training_outputs.resize(n, static_cast<Eigen::Index>(m));
  for (long i = 0; i < n; ++i) {
    const std::vector<std::string> tokens = lines.Next("a training point");
    if (tokens.size() != d + m) {
      lines.Fail("a training point needs " + std::to_string(d + m) + " values, got " +
                 std::to_string(tokens.size()));
    }
    const Eigen::VectorXd values = lines.Numbers(tokens);
    data.training_inputs.row(i) = values.head(static_cast<Eigen::Index>(d)).transpose();
    data.training_outputs.row(i) = values.tail(static_cast<Eigen::Index>(m)).transpose();
  }
  const long inducing = lines.Count(lines.Keyword("inducing_points", 1)[0], 100000000L);
  data.inducing_inputs.resize(inducing, static_cast<Eigen::Index>(d));
  for (long i = 0; i < inducing; ++i) {
    const std::vector<std::string> tokens = lines.Next("an inducing point");
    if (tokens.size() != d) {
      lines.Fail("an inducing point needs " + std::to_string(d) + " values, got " +
                 std::to_string(tokens.size()));
    }
    data.inducing_inputs.row(i) = lines.Numbers(tokens).transpose();
  }
  lines.Keyword("end", 0);
  try {
    return GpModel(std::move(data));
  } catch (const GpError& error) {
    lines.Fail(std::string("content is inconsistent: ") + error.what(), false);
  }
}

void SaveGpModel(const GpModel& model, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw GpError("cannot open '" + path + "' for writing");
  WriteGpModel(model, out);
  out.close();
  if (!out) throw GpError("writing '" + path + "' failed");
}

GpModel LoadGpModel(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw GpError("cannot open model file '" + path + "'");
  return ReadGpModel(in, path);
}

}  // namespace auvsim
