// Single-thread MLP throughput (docs/benchmarks.md, "nn"): training samples/s (forward +
// backward + Adam step, batch 256, float) and inference samples/s at batch 1 and 1024; the
// gradient-norm clip of the self-model fit (a 14-256-256-11 member's gradient, below the clip).

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <Eigen/Core>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/loss.hpp"
#include "selfmodel/nn/mlp.hpp"

using namespace selfmodel;

namespace {

MlpSpec spec_for(int which) {
  return which == 0 ? MlpSpec({50, 256, 256, 40}, Activation::kRelu)
                    : MlpSpec({28, 64, 64, 8}, Activation::kTanh);
}

void BM_Train(benchmark::State& state) {
  const MlpSpec spec = spec_for(static_cast<int>(state.range(0)));
  const Eigen::Index batch = state.range(1);
  Rng rng(1);
  Mlp<float> net(spec, rng);
  MlpWorkspace<float> ws(spec, batch);
  Adam<float> adam(net.num_params(), AdamOptions{1e-4, 0.9, 0.999, 1e-8, 0.0});
  const Eigen::MatrixXf X = Eigen::MatrixXf::Random(spec.input_dim(), batch);
  const Eigen::MatrixXf T = Eigen::MatrixXf::Random(spec.output_dim(), batch);
  Eigen::MatrixXf dY(spec.output_dim(), batch);
  Eigen::VectorXf grad(net.num_params());
  for (auto _ : state) {
    const auto Y = net.forward(X, ws);
    benchmark::DoNotOptimize(mse_loss(Y, T, dY));
    grad.setZero();
    net.backward(ws, dY, grad);
    adam.step(net.params(), grad);
    benchmark::ClobberMemory();
  }
  state.SetLabel(spec.to_string());
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(batch), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Infer(benchmark::State& state) {
  const MlpSpec spec = spec_for(static_cast<int>(state.range(0)));
  const Eigen::Index batch = state.range(1);
  Rng rng(2);
  Mlp<float> net(spec, rng);
  MlpWorkspace<float> ws(spec, batch);
  const Eigen::MatrixXf X = Eigen::MatrixXf::Random(spec.input_dim(), batch);
  for (auto _ : state) {
    const auto Y = net.forward(X, ws);
    benchmark::DoNotOptimize(Y.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(spec.to_string());
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(batch), benchmark::Counter::kIsIterationInvariantRate);
}

// One clip of a self-model member's gradient (14-256-256-11, 72k floats) whose norm is below
// max_norm, as in most minibatches of a fit: arg 0 clip_grad_norm (index-ordered sum),
// 1 clip_grad_norm_if_over (unordered bound first). The same gradients either way.
void BM_ClipGradNorm(benchmark::State& state) {
  const MlpSpec spec({14, 256, 256, 11}, Activation::kSilu);
  Eigen::VectorXf grad = Eigen::VectorXf::Random(spec.num_params()) * 1e-3f;
  const bool if_over = state.range(0) == 1;
  for (auto _ : state) {
    if (if_over)
      benchmark::DoNotOptimize(clip_grad_norm_if_over(10.0, grad));
    else
      benchmark::DoNotOptimize(clip_grad_norm(10.0, grad));
    benchmark::ClobberMemory();
  }
  state.SetLabel(if_over ? "clip_grad_norm_if_over" : "clip_grad_norm");
}

}  // namespace

// args: {net (0 = 50-256-256-40 relu, 1 = 28-64-64-8 tanh), batch}
BENCHMARK(BM_Train)->Args({0, 256})->Args({1, 256})->UseRealTime();
BENCHMARK(BM_Infer)->Args({0, 1})->Args({0, 1024})->Args({1, 1})->Args({1, 1024})->UseRealTime();
BENCHMARK(BM_ClipGradNorm)->Arg(0)->Arg(1);

BENCHMARK_MAIN();
