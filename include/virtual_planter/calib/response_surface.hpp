// Least-squares response-surface models in coded factors and their analysis of variance
// (Montgomery, Design and Analysis of Experiments, 8th ed., ch. 6 and 10; Myers & Montgomery,
// Response Surface Methodology, 3rd ed., ch. 2-3).
//
// Models: linear y = b0 + sum b_i x_i; interaction adds every b_ij x_i x_j (i < j); quadratic adds
// also every b_ii x_i^2. Term names are "X1", "X1*X2" and "X1^2" built from the factor names.
// The coefficients solve min |y - X b|^2 by a column-pivoting Householder QR of the model matrix X.
//
// ANOVA (n runs, p coefficients including the intercept):
//   SS_total = sum (y - ybar)^2,  SS_res = sum (y - X b)^2,  df_res = n - p,
//   SS_model = SS_total - SS_res with df p - 1, F = MS_model / MS_res.
//   Term sums of squares are partial ("adjusted", Type III) sums of squares: the increase in SS_res
//   when only that term is dropped from the full model, with 1 degree of freedom each, and
//   F = MS_term / MS_res. For orthogonal designs (2^k factorials, Plackett-Burman) they equal the
//   sequential sums of squares; for non-orthogonal designs (a CCD with quadratic terms) they do not
//   add up to SS_model. p-values are P(F(df, df_res) > F) (f_distribution.hpp).
//   R^2 = 1 - SS_res / SS_total, R^2_adj = 1 - (SS_res / df_res) / (SS_total / (n - 1)).
//   Lack of fit (Montgomery sec. 10.6.1): runs with identical coded levels (within 1e-9) form
//   replicate groups; SS_pure_error = sum over groups of sum (y - ybar_group)^2 with
//   df_pe = sum (n_group - 1); SS_lof = SS_res - SS_pure_error with df_lof = df_res - df_pe and
//   F_lof = MS_lof / MS_pure_error. It is reported only when df_pe > 0 and df_lof > 0.
//   A saturated model (df_res = 0) is still fitted; then MS_res, every F and p and R^2_adj are NaN.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace vp::calib {

enum class ModelKind { kLinear, kInteraction, kQuadratic };

// "linear", "interaction" or "quadratic"; std::invalid_argument listing the allowed values.
ModelKind parse_model_kind(const std::string& text);
std::string model_kind_name(ModelKind kind);

// A model term over factor indices: intercept (first = second = -1), main effect x_first
// (second = -1), interaction x_first * x_second (first < second) or pure quadratic x_first^2
// (first = second).
struct ModelTerm {
  int first = -1;
  int second = -1;
};

// Terms of KIND for FACTORS factors: intercept, main effects, interactions (X1*X2, X1*X3, ...,
// X2*X3, ...), pure quadratics, in that order.
std::vector<ModelTerm> model_terms(int factors, ModelKind kind);
// "intercept", "X1", "X1*X2" or "X1^2" with the given factor names.
std::string term_name(const ModelTerm& term, const std::vector<std::string>& factor_names);
// Model matrix: one row per run of X_CODED, one column per model_terms(x_coded.cols(), kind).
Eigen::MatrixXd model_matrix(const Eigen::MatrixXd& x_coded, ModelKind kind);

struct TermRow {
  std::string name;
  double coef = 0.0;
  double ss = 0.0;  // partial (Type III) sum of squares
  double df = 1.0;
  double ms = 0.0;
  double f = 0.0;
  double p = 0.0;
};

struct Anova {
  std::vector<TermRow> terms;  // every term except the intercept, in model_terms order
  double intercept = 0.0;
  double model_ss = 0.0, model_df = 0.0, model_ms = 0.0, model_f = 0.0, model_p = 0.0;
  double residual_ss = 0.0, residual_df = 0.0, residual_ms = 0.0;
  bool has_lack_of_fit = false;  // when false the lof_* and pure_error_* fields are NaN
  double lof_ss = 0.0, lof_df = 0.0, lof_ms = 0.0, lof_f = 0.0, lof_p = 0.0;
  double pure_error_ss = 0.0, pure_error_df = 0.0;
  double r2 = 0.0, r2_adj = 0.0, total_ss = 0.0;
};

struct ResponseSurface {
  ModelKind kind = ModelKind::kLinear;
  std::vector<std::string> factors;
  std::vector<ModelTerm> terms;  // model_terms(factors.size(), kind), intercept first
  Eigen::VectorXd beta;          // one coefficient per term
  Anova anova;
};

// Fits KIND to runs X_CODED (rows = runs, cols = factors named FACTOR_NAMES) and responses Y.
// Throws std::invalid_argument for mismatched sizes, duplicate or empty factor names and
// non-finite values, and std::runtime_error "singular design: term T is aliased with ..." naming
// the first term that is linearly dependent on the terms before it (this includes fewer runs than
// terms).
ResponseSurface fit_response_surface(const Eigen::MatrixXd& x_coded, const Eigen::VectorXd& y,
                                     const std::vector<std::string>& factor_names, ModelKind kind);

// The same fit on the columns FACTORS (coded levels) and RESPONSE of the numeric CSV file DATA
// (csv_table.hpp); its errors are prefixed with the file's name.
ResponseSurface fit_response_surface_csv(const std::string& data,
                                         const std::vector<std::string>& factors,
                                         const std::string& response, ModelKind kind);

// Predicted response and its gradient with respect to the coded factors at X_CODED
// (std::invalid_argument when its size is not the number of factors).
double predict(const ResponseSurface& surface, const Eigen::VectorXd& x_coded);
Eigen::VectorXd predict_gradient(const ResponseSurface& surface, const Eigen::VectorXd& x_coded);

// JSON value of V with 17 significant digits; NaN and infinities become null.
std::string json_number(double v);
// JSON string literal of S with '"', '\\' and control characters escaped.
std::string json_string(const std::string& s);

// {"terms":[{"name":..,"coef":..,"ss":..,"df":..,"ms":..,"f":..,"p":..},..],
//  "model":{"ss":..,"df":..,"f":..,"p":..},"residual":{"ss":..,"df":..},
//  "lack_of_fit":{"ss":..,"df":..,"f":..,"p":..,"pure_error_ss":..,"pure_error_df":..} or null,
//  "r2":..,"r2_adj":..,"intercept":..} on one line.
std::string anova_json(const Anova& anova);

}  // namespace vp::calib
