#include "virtual_planter/calib/response_surface.hpp"

#include "virtual_planter/calib/csv_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "virtual_planter/calib/csv_table.hpp"
#include "virtual_planter/calib/f_distribution.hpp"

namespace vp::calib {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Relative pivot threshold below which a model-matrix column counts as linearly dependent.
constexpr double kRankThreshold = 1e-10;
// Coded levels closer than this belong to the same replicate group for lack of fit.
constexpr double kReplicateTolerance = 1e-9;

double term_value(const ModelTerm& t, const Eigen::VectorXd& x) {
  if (t.first < 0) return 1.0;
  if (t.second < 0) return x(t.first);
  return x(t.first) * x(t.second);
}

Eigen::ColPivHouseholderQR<Eigen::MatrixXd> decompose(const Eigen::MatrixXd& m) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  qr.setThreshold(kRankThreshold);
  return qr;
}

double residual_ss(const Eigen::MatrixXd& m, const Eigen::VectorXd& y) {
  return (y - m * decompose(m).solve(y)).squaredNorm();
}

Eigen::MatrixXd without_column(const Eigen::MatrixXd& m, Eigen::Index column) {
  Eigen::MatrixXd out(m.rows(), m.cols() - 1);
  out << m.leftCols(column), m.rightCols(m.cols() - column - 1);
  return out;
}

// Throws "singular design" naming the first column of M that depends on the columns before it.
void check_full_rank(const Eigen::MatrixXd& m, const std::vector<std::string>& names) {
  if (decompose(m).rank() == m.cols()) return;
  for (Eigen::Index j = 1; j < m.cols(); ++j) {
    if (decompose(m.leftCols(j + 1)).rank() == j + 1) continue;
    const Eigen::VectorXd c = decompose(m.leftCols(j)).solve(m.col(j));
    std::string partners;
    for (Eigen::Index i = 0; i < j; ++i)
      if (std::abs(c(i)) > 1e-6 * c.cwiseAbs().maxCoeff())
        partners += (partners.empty() ? "" : ", ") + names[i];
    throw std::runtime_error("singular design: term " + names[j] +
                             " is aliased with (linearly dependent on) " +
                             (partners.empty() ? "the preceding terms" : partners) + "; " +
                             std::to_string(m.rows()) + " runs, " + std::to_string(m.cols()) +
                             " model terms; use a smaller model or a design that separates them");
  }
  throw std::runtime_error("singular design: the model matrix of " + std::to_string(m.cols()) +
                           " terms over " + std::to_string(m.rows()) + " runs is rank deficient");
}

// Pure-error sum of squares and degrees of freedom over groups of identical coded rows.
void pure_error(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double* ss, double* df) {
  std::vector<int> group(x.rows(), -1);
  *ss = 0.0;
  *df = 0.0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    if (group[i] >= 0) continue;
    std::vector<Eigen::Index> members = {i};
    for (Eigen::Index j = i + 1; j < x.rows(); ++j)
      if (group[j] < 0 && (x.row(j) - x.row(i)).cwiseAbs().maxCoeff() <= kReplicateTolerance) {
        group[j] = static_cast<int>(i);
        members.push_back(j);
      }
    double mean = 0.0;
    for (Eigen::Index m : members) mean += y(m);
    mean /= static_cast<double>(members.size());
    for (Eigen::Index m : members) *ss += (y(m) - mean) * (y(m) - mean);
    *df += static_cast<double>(members.size() - 1);
  }
}

// F = ms / ms_den and its p-value with (df, df_den); NaN when df_den is 0.
void f_test(double ms, double df, double ms_den, double df_den, double* f, double* p) {
  if (!(df_den > 0.0) || !(df > 0.0)) {
    *f = kNaN;
    *p = kNaN;
    return;
  }
  *f = ms / ms_den;
  *p = f_distribution_sf(*f, df, df_den);
}

}  // namespace

ModelKind parse_model_kind(const std::string& text) {
  if (text == "linear") return ModelKind::kLinear;
  if (text == "interaction") return ModelKind::kInteraction;
  if (text == "quadratic") return ModelKind::kQuadratic;
  throw std::invalid_argument("unknown model '" + text +
                              "'; allowed: linear, interaction, quadratic");
}

std::string model_kind_name(ModelKind kind) {
  switch (kind) {
    case ModelKind::kLinear:
      return "linear";
    case ModelKind::kInteraction:
      return "interaction";
    case ModelKind::kQuadratic:
      return "quadratic";
  }
  return "";
}

std::vector<ModelTerm> model_terms(int factors, ModelKind kind) {
  std::vector<ModelTerm> terms = {ModelTerm{}};
  for (int i = 0; i < factors; ++i) terms.push_back({i, -1});
  if (kind == ModelKind::kLinear) return terms;
  for (int i = 0; i < factors; ++i)
    for (int j = i + 1; j < factors; ++j) terms.push_back({i, j});
  if (kind == ModelKind::kQuadratic)
    for (int i = 0; i < factors; ++i) terms.push_back({i, i});
  return terms;
}

std::string term_name(const ModelTerm& term, const std::vector<std::string>& factor_names) {
  if (term.first < 0) return "intercept";
  const std::string& a = factor_names.at(term.first);
  if (term.second < 0) return a;
  if (term.second == term.first) return a + "^2";
  return a + "*" + factor_names.at(term.second);
}

Eigen::MatrixXd model_matrix(const Eigen::MatrixXd& x_coded, ModelKind kind) {
  const std::vector<ModelTerm> terms = model_terms(static_cast<int>(x_coded.cols()), kind);
  Eigen::MatrixXd m(x_coded.rows(), static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index i = 0; i < x_coded.rows(); ++i) {
    const Eigen::VectorXd x = x_coded.row(i).transpose();
    for (std::size_t j = 0; j < terms.size(); ++j) m(i, j) = term_value(terms[j], x);
  }
  return m;
}

ResponseSurface fit_response_surface(const Eigen::MatrixXd& x_coded, const Eigen::VectorXd& y,
                                     const std::vector<std::string>& factor_names, ModelKind kind) {
  if (x_coded.cols() < 1 || x_coded.cols() != static_cast<Eigen::Index>(factor_names.size()))
    throw std::invalid_argument("fit_response_surface: " + std::to_string(x_coded.cols()) +
                                " factor columns but " + std::to_string(factor_names.size()) +
                                " factor names (need at least one)");
  if (x_coded.rows() != y.size() || y.size() < 2)
    throw std::invalid_argument("fit_response_surface: " + std::to_string(x_coded.rows()) +
                                " runs but " + std::to_string(y.size()) +
                                " responses (need at least two)");
  for (std::size_t i = 0; i < factor_names.size(); ++i)
    if (factor_names[i].empty() || std::find(factor_names.begin(), factor_names.begin() + i,
                                             factor_names[i]) != factor_names.begin() + i)
      throw std::invalid_argument("fit_response_surface: factor name '" + factor_names[i] +
                                  "' is empty or repeated");
  if (!x_coded.allFinite() || !y.allFinite())
    throw std::invalid_argument("fit_response_surface: factor levels and responses must be finite");

  ResponseSurface s;
  s.kind = kind;
  s.factors = factor_names;
  s.terms = model_terms(static_cast<int>(factor_names.size()), kind);
  std::vector<std::string> names;
  for (const ModelTerm& t : s.terms) names.push_back(term_name(t, factor_names));
  const Eigen::MatrixXd m = model_matrix(x_coded, kind);
  check_full_rank(m, names);
  s.beta = decompose(m).solve(y);

  const double n = static_cast<double>(y.size());
  const double p = static_cast<double>(m.cols());
  Anova& a = s.anova;
  a.intercept = s.beta(0);
  a.total_ss = (y.array() - y.mean()).square().sum();
  a.residual_ss = (y - m * s.beta).squaredNorm();
  a.residual_df = n - p;
  a.residual_ms = a.residual_df > 0.0 ? a.residual_ss / a.residual_df : kNaN;
  a.model_ss = a.total_ss - a.residual_ss;
  a.model_df = p - 1.0;
  a.model_ms = a.model_ss / a.model_df;
  f_test(a.model_ms, a.model_df, a.residual_ms, a.residual_df, &a.model_f, &a.model_p);
  for (Eigen::Index j = 1; j < m.cols(); ++j) {
    TermRow row;
    row.name = names[j];
    row.coef = s.beta(j);
    row.ss = std::max(0.0, residual_ss(without_column(m, j), y) - a.residual_ss);
    row.ms = row.ss / row.df;
    f_test(row.ms, row.df, a.residual_ms, a.residual_df, &row.f, &row.p);
    a.terms.push_back(row);
  }
  a.r2 = 1.0 - a.residual_ss / a.total_ss;
  a.r2_adj = a.residual_df > 0.0 ? 1.0 - a.residual_ms / (a.total_ss / (n - 1.0)) : kNaN;

  pure_error(x_coded, y, &a.pure_error_ss, &a.pure_error_df);
  a.lof_df = a.residual_df - a.pure_error_df;
  a.has_lack_of_fit = a.pure_error_df > 0.0 && a.lof_df > 0.0;
  if (a.has_lack_of_fit) {
    a.lof_ss = std::max(0.0, a.residual_ss - a.pure_error_ss);
    a.lof_ms = a.lof_ss / a.lof_df;
    f_test(a.lof_ms, a.lof_df, a.pure_error_ss / a.pure_error_df, a.pure_error_df, &a.lof_f,
           &a.lof_p);
  } else {
    a.lof_ss = a.lof_df = a.lof_ms = a.lof_f = a.lof_p = kNaN;
    a.pure_error_ss = a.pure_error_df = kNaN;
  }
  return s;
}

double predict(const ResponseSurface& surface, const Eigen::VectorXd& x_coded) {
  if (x_coded.size() != static_cast<Eigen::Index>(surface.factors.size()))
    throw std::invalid_argument("predict: " + std::to_string(x_coded.size()) +
                                " coded values for " + std::to_string(surface.factors.size()) +
                                " factors");
  double value = 0.0;
  for (std::size_t j = 0; j < surface.terms.size(); ++j)
    value += surface.beta(j) * term_value(surface.terms[j], x_coded);
  return value;
}

Eigen::VectorXd predict_gradient(const ResponseSurface& surface, const Eigen::VectorXd& x_coded) {
  if (x_coded.size() != static_cast<Eigen::Index>(surface.factors.size()))
    throw std::invalid_argument("predict_gradient: " + std::to_string(x_coded.size()) +
                                " coded values for " + std::to_string(surface.factors.size()) +
                                " factors");
  Eigen::VectorXd g = Eigen::VectorXd::Zero(x_coded.size());
  for (std::size_t j = 0; j < surface.terms.size(); ++j) {
    const ModelTerm& t = surface.terms[j];
    const double b = surface.beta(j);
    if (t.first < 0) continue;
    if (t.second < 0) {
      g(t.first) += b;
    } else {
      g(t.first) += b * x_coded(t.second);
      g(t.second) += b * x_coded(t.first);
    }
  }
  return g;
}

std::string json_number(double v) {
  return std::isfinite(v) ? format_double(v) : "null";
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(ch));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string anova_json(const Anova& a) {
  std::string out = "{\"terms\":[";
  for (std::size_t i = 0; i < a.terms.size(); ++i) {
    const TermRow& t = a.terms[i];
    out += (i ? ",{\"name\":" : "{\"name\":") + json_string(t.name) +
           ",\"coef\":" + json_number(t.coef) + ",\"ss\":" + json_number(t.ss) +
           ",\"df\":" + json_number(t.df) + ",\"ms\":" + json_number(t.ms) +
           ",\"f\":" + json_number(t.f) + ",\"p\":" + json_number(t.p) + "}";
  }
  out += "],\"model\":{\"ss\":" + json_number(a.model_ss) + ",\"df\":" + json_number(a.model_df) +
         ",\"f\":" + json_number(a.model_f) + ",\"p\":" + json_number(a.model_p) + "}";
  out += ",\"residual\":{\"ss\":" + json_number(a.residual_ss) +
         ",\"df\":" + json_number(a.residual_df) + "}";
  if (a.has_lack_of_fit)
    out += ",\"lack_of_fit\":{\"ss\":" + json_number(a.lof_ss) +
           ",\"df\":" + json_number(a.lof_df) + ",\"f\":" + json_number(a.lof_f) +
           ",\"p\":" + json_number(a.lof_p) + ",\"pure_error_ss\":" + json_number(a.pure_error_ss) +
           ",\"pure_error_df\":" + json_number(a.pure_error_df) + "}";
  else
    out += ",\"lack_of_fit\":null";
  out += ",\"r2\":" + json_number(a.r2) + ",\"r2_adj\":" + json_number(a.r2_adj) +
         ",\"intercept\":" + json_number(a.intercept) + "}";
  return out;
}

ResponseSurface fit_response_surface_csv(const std::string& data,
                                         const std::vector<std::string>& factors,
                                         const std::string& response, ModelKind kind) {
  std::vector<std::string> columns = factors;
  columns.push_back(response);
  const CsvTable table = read_numeric_csv(data, columns);
  Eigen::MatrixXd x(table.rows.size(), factors.size());
  Eigen::VectorXd y(table.rows.size());
  const std::size_t y_col = column_index(table, response);
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const std::size_t c = column_index(table, factors[j]);
    for (std::size_t i = 0; i < table.rows.size(); ++i) x(i, j) = table.rows[i][c];
  }
  for (std::size_t i = 0; i < table.rows.size(); ++i) y(i) = table.rows[i][y_col];
  try {
    return fit_response_surface(x, y, factors, kind);
  } catch (const std::exception& e) {
    throw std::runtime_error(data + ": " + e.what());
  }
}

}  // namespace vp::calib
