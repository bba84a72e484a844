#pragma once
// A multilayer perceptron whose layer widths are template parameters: tanh on every hidden layer,
// linear output. The parameters (Model) live in one heap vector allocated once and are viewed as
// fixed-size Eigen maps; the buffers of the batched forward/backward passes live in MlpDataTpl
// (Data), allocated once for a maximum batch, so no pass allocates.
//
// Flat parameter layout (what params(), gradients and Adam see), layer by layer from the input:
//   W_0 (width[1] × width[0], column-major), b_0, W_1, b_1, ..., W_{L-1}, b_{L-1}.
// torch.nn.Linear stores W as (out, in) row-major, so `weight.t().reshape(-1)` is W_l's block.
//
// Text format (save/load), one token group per line, '#' lines are comments:
//   lego-mlp 1
//   widths 120 64 32 2
//   params N
//   N lines with one number each, in the flat order, written as the shortest decimal that reads
//   back to the identical double (std::to_chars), so a save/load round trip is exact.
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <tuple>
#include <type_traits>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/rng.hpp"
#include "lego/core/number.hpp"
#include "lego/core/types.hpp"

namespace lego::nn {

namespace detail {

// Compile-time facts about a stack of widths: layer l maps widths[l] → widths[l + 1].
template <int... Widths>
struct MlpShape {
  static_assert(sizeof...(Widths) >= 2, "an MLP needs at least an input and an output width");
  static_assert(((Widths > 0) && ...), "every width must be positive");
  static constexpr int kLayers = int(sizeof...(Widths)) - 1;
  static constexpr std::array<int, sizeof...(Widths)> widths{Widths...};
  // Offset of W_l in the flat parameter vector.
  static constexpr Eigen::Index weight_offset(int l) {
    Eigen::Index off = 0;
    for (int k = 0; k < l; ++k) off += Eigen::Index(widths[k + 1]) * (widths[k] + 1);
    return off;
  }
  // Offset of b_l in the flat parameter vector.
  static constexpr Eigen::Index bias_offset(int l) {
    return weight_offset(l) + Eigen::Index(widths[l + 1]) * widths[l];
  }
  static constexpr Eigen::Index num_params() { return weight_offset(kLayers); }
};

// Reads a text file line by line, counting lines for ParseErrors; skips blank and '#' lines.
class LineReader {
 public:
  LineReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  // The next non-blank, non-comment line; throws ParseError saying `expected` at end of input.
  std::string_view next(const char* expected) {
    while (std::getline(in_, line_)) {
      ++line_no_;
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      std::size_t p = 0;
      while (p < line_.size() && lego::is_space(line_[p])) ++p;
      if (p < line_.size() && line_[p] != '#') return line_;
    }
    fail(line_no_ + 1, 1, std::string("unexpected end of file, expected ") + expected);
  }
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
    throw ParseError(source_, line, column, message);
  }
  // Fails at the current line, at the column of `token` (a view into the current line).
  [[noreturn]] void fail_at(std::string_view token, const std::string& message) const {
    const std::size_t col = token.data() >= line_.data() && token.data() <= line_.data() + line_.size()
                                ? std::size_t(token.data() - line_.data()) + 1 : 1;
    fail(line_no_, col, message);
  }
  // The next line must be `keyword` followed by one non-negative integer; returns the integer.
  long long keyword_count(const char* keyword) {
    const std::string_view text = next(keyword);
    std::size_t pos = 0;
    const std::string_view key = lego::next_token(text, pos);
    if (key != keyword) fail_at(key, std::string("expected '") + keyword + "', got '" + std::string(key) + "'");
    const std::string_view tok = lego::next_token(text, pos);
    long long value = 0;
    if (const char* why = lego::parse_count(tok, value)) fail_at(tok.empty() ? key : tok, why);
    expect_end(text, pos);
    return value;
  }
  // Throws unless only whitespace follows `pos` on the current line.
  void expect_end(std::string_view text, std::size_t pos) const {
    const std::string_view extra = lego::next_token(text, pos);
    if (!extra.empty()) fail_at(extra, "expected the end of the line, got '" + std::string(extra) + "'");
  }
  const std::string& source() const { return source_; }
  // 1-based number of the line last returned by next().
  std::size_t line_number() const { return line_no_; }

 private:
  std::istream& in_;
  std::string source_;
  std::string line_;
  std::size_t line_no_ = 0;
};

// x ← tanh(x) elementwise, the one activation every pass uses (so single-sample and batched passes
// agree bit for bit). Eigen 3.4 vectorises tanh for float only; for double std::tanh was 15 % of a
// training run, so double uses tanh x = 1 − 2 / (e^{2x} + 1) on Eigen's vectorised exp: absolute error
// ≤ 3.4e-16 (measured on [−25, 25]; relative error grows like ε/|x| only for |x| ≪ 1, where the value
// is ≪ 1 anyway), exact limits ±1 (e^{2x} = ∞ gives 1, e^{2x} = 0 gives −1).
template <class Derived>
void tanh_in_place(const Eigen::MatrixBase<Derived>& x_) {
  auto& x = const_cast<Eigen::MatrixBase<Derived>&>(x_);
  using Scalar = typename Derived::Scalar;
  if constexpr (std::is_same_v<Scalar, double>) {
    x.array() = Scalar(1) - Scalar(2) / ((Scalar(2) * x.array()).exp() + Scalar(1));
  } else {
    x.array() = x.array().tanh();
  }
}

// Every layer product goes through these dynamic-size views, so one Eigen product kernel per scalar
// type serves every layer shape of every network in a program. With the fixed-size operands
// themselves Eigen instantiates its blocking and kernels once per shape, which made a translation
// unit using a few networks take minutes to compile; the run time is the same (at these sizes Eigen
// runs the same general kernels either way) and nothing allocates (the views bind without copies).
template <class S> using MatrixRef = Eigen::Ref<Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>>;
template <class S> using ConstMatrixRef = Eigen::Ref<const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>>;

// C = A B, or C += A B with accumulate.
template <class S>
void mul(MatrixRef<S> C, const ConstMatrixRef<S>& A, const ConstMatrixRef<S>& B, bool accumulate = false) {
  if (accumulate) C.noalias() += A * B;
  else C.noalias() = A * B;
}
// C = Aᵀ B.
template <class S>
void mul_tn(MatrixRef<S> C, const ConstMatrixRef<S>& A, const ConstMatrixRef<S>& B) {
  C.noalias() = A.transpose() * B;
}
// C += A Bᵀ.
template <class S>
void add_mul_nt(MatrixRef<S> C, const ConstMatrixRef<S>& A, const ConstMatrixRef<S>& B) {
  C.noalias() += A * B.transpose();
}

// obj.save(stream) into the file at path; throws Error naming the path and the system's reason.
template <class T>
void save_to_file(const T& obj, const std::string& path) {
  std::ofstream out(path);
  if (out) {
    obj.save(out);
    out.close();
  }
  if (!out) throw Error(path + ": cannot write: " + std::strerror(errno));
}
// obj.load(stream, path) from the file at path; a missing file is a ParseError naming it.
template <class T>
void load_from_file(T& obj, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, 0, "cannot open the file");
  obj.load(in, path);
}

}  // namespace detail

template <class Scalar, int... Widths>
class MlpTpl {
  using Shape = detail::MlpShape<Widths...>;

 public:
  static constexpr int kLayers = Shape::kLayers;
  static constexpr std::array<int, sizeof...(Widths)> kWidths = Shape::widths;
  static constexpr int kIn = Shape::widths[0];
  static constexpr int kOut = Shape::widths[kLayers];
  static constexpr Eigen::Index kNumParams = Shape::num_params();

  template <int L> using WeightMatrix = Eigen::Matrix<Scalar, Shape::widths[L + 1], Shape::widths[L]>;
  template <int L> using BiasVector = Eigen::Matrix<Scalar, Shape::widths[L + 1], 1>;
  using Input = Eigen::Matrix<Scalar, kIn, 1>;
  using Output = Eigen::Matrix<Scalar, kOut, 1>;
  using InputJacobian = Eigen::Matrix<Scalar, kOut, kIn>;
  using ParamVector = VectorX<Scalar>;
  using value_type = Scalar;

  // A network with every parameter zero (initialise with init_torch_default / init_xavier / load).
  MlpTpl() : params_(ParamVector::Zero(kNumParams)) {}

  // Offset of W_l / b_l in the flat parameter vector (the same for gradients).
  static constexpr Eigen::Index weight_offset(int l) { return Shape::weight_offset(l); }
  static constexpr Eigen::Index bias_offset(int l) { return Shape::bias_offset(l); }

  // All parameters as one flat vector (layout in the file comment); its size cannot change.
  const ParamVector& params() const { return params_; }
  Eigen::Ref<ParamVector> params() { return params_; }

  // W_l and b_l of this network as fixed-size views into params().
  template <int L> Eigen::Map<const WeightMatrix<L>> weight() const { return weight_in<L>(params_.data()); }
  template <int L> Eigen::Map<WeightMatrix<L>> weight() { return weight_in<L>(params_.data()); }
  template <int L> Eigen::Map<const BiasVector<L>> bias() const { return bias_in<L>(params_.data()); }
  template <int L> Eigen::Map<BiasVector<L>> bias() { return bias_in<L>(params_.data()); }
  // The W_l / b_l block of any flat vector with this layout (e.g. a gradient), as a fixed-size view.
  template <int L> static Eigen::Map<WeightMatrix<L>> weight_in(Scalar* flat) {
    return Eigen::Map<WeightMatrix<L>>(flat + weight_offset(L));
  }
  template <int L> static Eigen::Map<const WeightMatrix<L>> weight_in(const Scalar* flat) {
    return Eigen::Map<const WeightMatrix<L>>(flat + weight_offset(L));
  }
  template <int L> static Eigen::Map<BiasVector<L>> bias_in(Scalar* flat) {
    return Eigen::Map<BiasVector<L>>(flat + bias_offset(L));
  }
  template <int L> static Eigen::Map<const BiasVector<L>> bias_in(const Scalar* flat) {
    return Eigen::Map<const BiasVector<L>>(flat + bias_offset(L));
  }

  // torch.nn.Linear's default: every W_l and b_l entry ~ U(−1/√fan_in, 1/√fan_in) (kaiming_uniform_
  // with a = √5 gives exactly that bound). Draws layer by layer, W in storage order, then b.
  void init_torch_default(Rng& rng) {
    for (int l = 0; l < kLayers; ++l) {
      const double bound = 1.0 / std::sqrt(double(kWidths[l]));
      fill_uniform(rng, weight_offset(l), bias_offset(l), bound);
      fill_uniform(rng, bias_offset(l), weight_offset(l + 1), bound);
    }
  }
  // Glorot/Xavier uniform: W_l ~ U(±√(6 / (fan_in + fan_out))), b_l = 0 (torch.nn.init.xavier_uniform_).
  void init_xavier(Rng& rng) {
    for (int l = 0; l < kLayers; ++l) {
      fill_uniform(rng, weight_offset(l), bias_offset(l), std::sqrt(6.0 / double(kWidths[l] + kWidths[l + 1])));
      params_.segment(bias_offset(l), kWidths[l + 1]).setZero();
    }
  }

  // g(x) for one sample (fixed-size buffers on the stack, at most one width each).
  template <class Derived>
  Output forward(const Eigen::MatrixBase<Derived>& x) const {
    const Input x0 = x;
    return forward_from<0>(x0);
  }

  // ∂g/∂x (kOut × kIn) at one sample. The chain J = W_{L-1} D_{L-2} ··· D_0 W_0 (D_l = diag tanh′) is
  // accumulated from the narrower end, so no intermediate is larger than min(kIn, kOut) × width.
  template <class Derived>
  InputJacobian input_jacobian(const Eigen::MatrixBase<Derived>& x) const {
    std::tuple<Eigen::Matrix<Scalar, Widths, 1>...> d;  // d<l+1> = tanh′ of hidden layer l's output
    std::get<0>(d) = x;
    hidden_derivatives<0>(d);
    if constexpr (kIn <= kOut) {
      const Eigen::Matrix<Scalar, Shape::widths[1], kIn> t = weight<0>();
      return jacobian_forward<1>(d, t);
    } else {
      const Eigen::Matrix<Scalar, kOut, Shape::widths[kLayers - 1]> r = weight<kLayers - 1>();
      return jacobian_reverse<kLayers - 2>(d, r);
    }
  }

  // Writes the network in the text format of the file comment; exact for double and float.
  void save(std::ostream& out) const {
    out << "lego-mlp 1\nwidths";
    for (int w : kWidths) out << ' ' << w;
    out << "\nparams " << kNumParams << '\n';
    for (Eigen::Index i = 0; i < kNumParams; ++i) {
      write_number(out, double(params_[i]));
      out << '\n';
    }
    if (!out) throw Error("could not write the MLP");
  }
  // Reads a network saved by save(); throws ParseError (with line and column) on anything else,
  // including widths that differ from this type's and non-finite numbers. Leaves *this unchanged on error.
  void load(std::istream& in, const std::string& source = "<stream>") {
    detail::LineReader reader(in, source);
    load(reader);
  }
  void load(detail::LineReader& reader) {
    {
      const std::string_view text = reader.next("'lego-mlp 1'");
      std::size_t pos = 0;
      const std::string_view magic = lego::next_token(text, pos);
      const std::string_view version = lego::next_token(text, pos);
      if (magic != "lego-mlp" || version != "1")
        reader.fail_at(magic, "expected the header 'lego-mlp 1', got '" + std::string(text.substr(0, 40)) + "'");
      reader.expect_end(text, pos);
    }
    {
      const std::string_view text = reader.next("'widths ...'");
      std::size_t pos = 0;
      const std::string_view key = lego::next_token(text, pos);
      if (key != "widths") reader.fail_at(key, "expected 'widths', got '" + std::string(key) + "'");
      for (int w : kWidths) {
        const std::string_view tok = lego::next_token(text, pos);
        long long v = 0;
        if (const char* why = lego::parse_count(tok, v)) reader.fail_at(tok.empty() ? key : tok, why);
        if (v != w) reader.fail_at(tok, "expected width " + std::to_string(w) + ", got " + std::string(tok));
      }
      reader.expect_end(text, pos);
    }
    const long long n = reader.keyword_count("params");
    if (n != kNumParams)
      reader.fail(reader.line_number(), 0, "expected params " + std::to_string(kNumParams) + ", got " + std::to_string(n));
    ParamVector p(kNumParams);
    for (Eigen::Index i = 0; i < kNumParams; ++i) {
      const std::string_view text = reader.next("a parameter value");
      std::size_t pos = 0;
      const std::string_view tok = lego::next_token(text, pos);
      double v = 0;
      if (const char* why = lego::parse_finite_double(tok, v))
        reader.fail_at(tok, std::string(why) + " for parameter " + std::to_string(i) + ", got '" +
                                std::string(tok.substr(0, 40)) + "'");
      reader.expect_end(text, pos);
      p[i] = Scalar(v);
    }
    params_ = p;
  }
  // save()/load() to and from a file; errors name the file.
  void save_file(const std::string& path) const { detail::save_to_file(*this, path); }
  void load_file(const std::string& path) { detail::load_from_file(*this, path); }

 private:
  void fill_uniform(Rng& rng, Eigen::Index begin, Eigen::Index end, double bound) {
    for (Eigen::Index i = begin; i < end; ++i) params_[i] = Scalar(rng.uniform(-bound, bound));
  }

  template <int L>
  Eigen::Matrix<Scalar, Shape::widths[kLayers], 1> forward_from(const Eigen::Matrix<Scalar, Shape::widths[L], 1>& h) const {
    Eigen::Matrix<Scalar, Shape::widths[L + 1], 1> a = bias<L>();
    detail::mul<Scalar>(a, weight<L>(), h, /*accumulate=*/true);
    if constexpr (L + 1 < kLayers) {
      detail::tanh_in_place(a);
      return forward_from<L + 1>(a);
    } else {
      return a;
    }
  }

  // Fills d<l+1> with tanh′(a_l) = 1 − tanh²(a_l) for every hidden layer l ≥ L, given the input in d<0>
  // for L = 0 (the activations pass through d<l+1> on the way).
  template <int L, class Tuple>
  void hidden_derivatives(Tuple& d) const {
    if constexpr (L + 1 < kLayers) {
      auto& out = std::get<L + 1>(d);
      out = bias<L>();
      detail::mul<Scalar>(out, weight<L>(), std::get<L>(d), /*accumulate=*/true);
      detail::tanh_in_place(out);
      hidden_derivatives<L + 1>(d);
      // Activations of layer L+1 are no longer needed: turn h into tanh′ = 1 − h² now.
      out = (Scalar(1) - out.array().square()).matrix();
    }
  }
  // Forward-mode: T holds ∂a_{L-1}/∂x (width[L] × kIn); returns ∂g/∂x.
  template <int L, class Tuple>
  InputJacobian jacobian_forward(const Tuple& d, const Eigen::Matrix<Scalar, Shape::widths[L], kIn>& t) const {
    if constexpr (L == kLayers) {
      return t;
    } else {
      const Eigen::Matrix<Scalar, Shape::widths[L], kIn> h = std::get<L>(d).asDiagonal() * t;
      Eigen::Matrix<Scalar, Shape::widths[L + 1], kIn> next;
      detail::mul<Scalar>(next, weight<L>(), h);
      return jacobian_forward<L + 1>(d, next);
    }
  }
  // Reverse-mode: R holds ∂g/∂h_L (kOut × width[L+1]); returns ∂g/∂x.
  template <int L, class Tuple>
  InputJacobian jacobian_reverse(const Tuple& d, const Eigen::Matrix<Scalar, kOut, Shape::widths[L + 1]>& r) const {
    if constexpr (L < 0) {
      return r;
    } else {
      const Eigen::Matrix<Scalar, kOut, Shape::widths[L + 1]> ra = r * std::get<L + 1>(d).asDiagonal();
      Eigen::Matrix<Scalar, kOut, Shape::widths[L]> next;
      detail::mul<Scalar>(next, ra, weight<L>());
      return jacobian_reverse<L - 1>(d, next);
    }
  }

  ParamVector params_;
};

// Buffers of the batched passes of one MlpTpl<Scalar, Widths...>, for up to max_batch columns.
template <class Scalar, int... Widths>
struct MlpDataTpl {
  using Net = MlpTpl<Scalar, Widths...>;

  explicit MlpDataTpl(Eigen::Index max_batch_) : max_batch(max_batch_) {
    require(max_batch_ > 0, "MlpData: max_batch must be positive");
    std::apply([&](auto&... m) { (m.setZero(m.RowsAtCompileTime, max_batch_), ...); }, h);
    std::apply([&](auto&... m) { (m.setZero(m.RowsAtCompileTime, max_batch_), ...); }, delta);
  }

  // Outputs of the last forward (kOut × batch).
  Eigen::Block<const Eigen::Matrix<Scalar, Net::kOut, Eigen::Dynamic>, Net::kOut, Eigen::Dynamic, true> output() const {
    return std::get<Net::kLayers>(h).leftCols(batch);
  }
  // ∂loss/∂input of the last backward with input_gradient = true (kIn × batch).
  Eigen::Block<const Eigen::Matrix<Scalar, Net::kIn, Eigen::Dynamic>, Net::kIn, Eigen::Dynamic, true> input_gradient() const {
    return std::get<0>(delta).leftCols(batch);
  }

  Eigen::Index max_batch;
  Eigen::Index batch = 0;  // columns of the last forward
  // h<l>: the input (l = 0), the tanh activations of hidden layers, the output (l = kLayers).
  std::tuple<Eigen::Matrix<Scalar, Widths, Eigen::Dynamic>...> h;
  // delta<l>: ∂loss/∂(pre-activation of the layer that outputs width l); delta<0> = ∂loss/∂input.
  std::tuple<Eigen::Matrix<Scalar, Widths, Eigen::Dynamic>...> delta;
};

namespace detail {

template <int L, class Scalar, int... W>
void forward_layers(const MlpTpl<Scalar, W...>& net, MlpDataTpl<Scalar, W...>& data) {
  using Net = MlpTpl<Scalar, W...>;
  if constexpr (L < Net::kLayers) {
    const Eigen::Index n = data.batch;
    auto& out = std::get<L + 1>(data.h);
    mul<Scalar>(out.leftCols(n), net.template weight<L>(), std::get<L>(data.h).leftCols(n));
    out.leftCols(n).colwise() += net.template bias<L>();
    if constexpr (L + 1 < Net::kLayers) tanh_in_place(out.leftCols(n));
    forward_layers<L + 1>(net, data);
  }
}

template <int L, class Scalar, int... W>
void backward_layers(const MlpTpl<Scalar, W...>& net, MlpDataTpl<Scalar, W...>& data, Scalar* grad,
                     bool input_gradient) {
  using Net = MlpTpl<Scalar, W...>;
  if constexpr (L >= 0) {
    const Eigen::Index n = data.batch;
    const auto& d = std::get<L + 1>(data.delta);
    const auto& in = std::get<L>(data.h);
    add_mul_nt<Scalar>(Net::template weight_in<L>(grad), d.leftCols(n), in.leftCols(n));
    Net::template bias_in<L>(grad) += d.leftCols(n).rowwise().sum();
    if (L > 0 || input_gradient) {
      auto& prev = std::get<L>(data.delta);
      mul_tn<Scalar>(prev.leftCols(n), net.template weight<L>(), d.leftCols(n));
      // tanh′ = 1 − h² of the hidden layer below (the input layer has no activation).
      if constexpr (L > 0) prev.leftCols(n).array() *= Scalar(1) - in.leftCols(n).array().square();
    }
    backward_layers<L - 1>(net, data, grad, input_gradient);
  }
}

}  // namespace detail

// Runs the network on the columns of X (kIn × n, 1 ≤ n ≤ data.max_batch) and keeps every activation
// in data for backward(); the outputs are data.output().
template <class Scalar, int... W, class Derived>
void forward(const MlpTpl<Scalar, W...>& net, MlpDataTpl<Scalar, W...>& data, const Eigen::MatrixBase<Derived>& X) {
  using Net = MlpTpl<Scalar, W...>;
  require(X.rows() == Net::kIn, "mlp forward: X must have kIn rows");
  require(X.cols() >= 1 && X.cols() <= data.max_batch, "mlp forward: batch size must be in [1, max_batch]");
  data.batch = X.cols();
  std::get<0>(data.h).leftCols(data.batch) = X;
  detail::forward_layers<0>(net, data);
}

// Given dY = ∂loss/∂output of the last forward (kOut × batch), adds ∂loss/∂params to grad (the flat
// layout, size kNumParams); with input_gradient, also leaves ∂loss/∂X in data.input_gradient().
template <class Scalar, int... W, class Derived>
void backward(const MlpTpl<Scalar, W...>& net, MlpDataTpl<Scalar, W...>& data, const Eigen::MatrixBase<Derived>& dY,
              Eigen::Ref<typename MlpTpl<Scalar, W...>::ParamVector> grad, bool input_gradient = false) {
  using Net = MlpTpl<Scalar, W...>;
  require(data.batch > 0, "mlp backward: call forward first");
  require(dY.rows() == Net::kOut && dY.cols() == data.batch, "mlp backward: dY must be kOut × batch");
  require(grad.size() == Net::kNumParams, "mlp backward: grad must have kNumParams entries");
  std::get<Net::kLayers>(data.delta).leftCols(data.batch) = dY;
  detail::backward_layers<Net::kLayers - 1>(net, data, grad.data(), input_gradient);
}

}  // namespace lego::nn
