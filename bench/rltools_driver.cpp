// RLtools' own SAC or TD3 training loop on its C++ Pendulum-v1, for
// bench/rltools_compare.py. Nothing of RLtools' algorithms is changed; the
// settings come in as macros:
//   ALGORITHM_SAC or ALGORITHM_TD3, CFG_HIDDEN_DIM, CFG_NUM_LAYERS (layers incl. the
//   output one: 3 = two hidden layers), CFG_ACTIVATION (RELU or TANH), CFG_BATCH_SIZE,
//   CFG_WARMUP_STEPS, CFG_STEP_LIMIT, CFG_BUFFER_CAP, and CFG_EVAL_EPISODES (0: no
//   evaluation, the timed configuration; N: N deterministic episodes at the
//   end, printed as `return <mean>`, for the return check).
// The includes of RLtools' own training interface (interface/training/training.cpp).
#include <rl_tools/operations/cpu_mux.h>
#include <rl_tools/rl/environments/pendulum/operations_cpu.h>
#include <rl_tools/nn/optimizers/adam/instance/operations_generic.h>
#include <rl_tools/nn/operations_cpu_mux.h>
#include <rl_tools/nn/layers/sample_and_squash/operations_generic.h>
#include <rl_tools/nn/layers/standardize/operations_generic.h>
#include <rl_tools/nn/layers/td3_sampling/operations_generic.h>
#include <rl_tools/nn_models/mlp_unconditional_stddev/operations_generic.h>
#include <rl_tools/nn_models/mlp/operations_generic.h>
#include <rl_tools/nn_models/sequential/operations_generic.h>
#include <rl_tools/nn/optimizers/adam/operations_generic.h>
#ifdef ALGORITHM_SAC
#include <rl_tools/rl/algorithms/sac/loop/core/config.h>
#include <rl_tools/rl/algorithms/sac/loop/core/operations_generic.h>
#else
#include <rl_tools/rl/algorithms/td3/loop/core/config.h>
#include <rl_tools/rl/algorithms/td3/loop/core/operations_generic.h>
#endif
#include <rl_tools/rl/loop/steps/evaluation/config.h>
#include <rl_tools/rl/loop/steps/evaluation/operations_generic.h>
#include <cstdio>
#include <cstdlib>

namespace rlt = rl_tools;

using DEVICE = rlt::devices::DEVICE_FACTORY<>;
using RNG = DEVICE::SPEC::RANDOM::ENGINE<>;
using T = float;
using TYPE_POLICY = rlt::numeric_types::Policy<T>;
using TI = typename DEVICE::index_t;
using PENDULUM_SPEC = rlt::rl::environments::pendulum::Specification<T, TI, rlt::rl::environments::pendulum::DefaultParameters<T>>;
using ENVIRONMENT = rlt::rl::environments::Pendulum<PENDULUM_SPEC>;

#ifdef ALGORITHM_SAC
namespace core = rlt::rl::algorithms::sac::loop::core;
using BASE = core::DefaultParameters<TYPE_POLICY, TI, ENVIRONMENT>;
struct PARAMETERS : BASE {
    struct SAC_PARAMETERS : rlt::rl::algorithms::sac::DefaultParameters<TYPE_POLICY, TI, ENVIRONMENT::ACTION_DIM> {
        static constexpr TI ACTOR_BATCH_SIZE = CFG_BATCH_SIZE;
        static constexpr TI CRITIC_BATCH_SIZE = CFG_BATCH_SIZE;
    };
#else
namespace core = rlt::rl::algorithms::td3::loop::core;
using BASE = core::DefaultParameters<TYPE_POLICY, TI, ENVIRONMENT>;
struct PARAMETERS : BASE {
    struct TD3_PARAMETERS : rlt::rl::algorithms::td3::DefaultParameters<TYPE_POLICY, TI> {
        static constexpr TI ACTOR_BATCH_SIZE = CFG_BATCH_SIZE;
        static constexpr TI CRITIC_BATCH_SIZE = CFG_BATCH_SIZE;
    };
#endif
    static constexpr TI N_WARMUP_STEPS = CFG_WARMUP_STEPS;
    static constexpr TI N_WARMUP_STEPS_CRITIC = CFG_WARMUP_STEPS;
    static constexpr TI N_WARMUP_STEPS_ACTOR = CFG_WARMUP_STEPS;
    static constexpr TI STEP_LIMIT = CFG_STEP_LIMIT;
    static constexpr TI REPLAY_BUFFER_CAP = CFG_BUFFER_CAP;
    static constexpr TI ACTOR_HIDDEN_DIM = CFG_HIDDEN_DIM;
    static constexpr TI ACTOR_NUM_LAYERS = CFG_NUM_LAYERS;
    static constexpr auto ACTOR_ACTIVATION_FUNCTION = rlt::nn::activation_functions::ActivationFunction::CFG_ACTIVATION;
    static constexpr TI CRITIC_HIDDEN_DIM = CFG_HIDDEN_DIM;
    static constexpr TI CRITIC_NUM_LAYERS = CFG_NUM_LAYERS;
    static constexpr auto CRITIC_ACTIVATION_FUNCTION = rlt::nn::activation_functions::ActivationFunction::CFG_ACTIVATION;
};
using CORE_CONFIG = core::Config<TYPE_POLICY, TI, RNG, ENVIRONMENT, PARAMETERS>;
#if CFG_EVAL_EPISODES > 0
template <typename NEXT>
struct EVAL_PARAMETERS : rlt::rl::loop::steps::evaluation::Parameters<TYPE_POLICY, TI, NEXT> {
    static constexpr TI EVALUATION_INTERVAL = CFG_STEP_LIMIT;
    static constexpr TI NUM_EVALUATION_EPISODES = CFG_EVAL_EPISODES;
    static constexpr TI N_EVALUATIONS = 2;
};
using LOOP_CONFIG = rlt::rl::loop::steps::evaluation::Config<CORE_CONFIG, EVAL_PARAMETERS<CORE_CONFIG>>;
#else
using LOOP_CONFIG = CORE_CONFIG;
#endif
using LOOP_STATE = typename LOOP_CONFIG::template State<LOOP_CONFIG>;

int main(int argc, char** argv) {
    TI seed = argc > 1 ? std::atoi(argv[1]) : 0;
    DEVICE device;
    LOOP_STATE ts;
    rlt::malloc(device, ts);
    rlt::init(device, ts, seed);
    while (!rlt::step(device, ts)) {
    }
#if CFG_EVAL_EPISODES > 0
    // The evaluation after the last step is the second one (the first is at step 0).
    std::printf("return %f\n", (double)rlt::get(ts.evaluation_results, 0, 1).returns_mean);
#endif
    rlt::free(device, ts);
    return 0;
}
