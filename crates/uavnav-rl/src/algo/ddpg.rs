//! DDPG is TD3 with its three additions switched off: one critic, the actor
//! and targets updated every step, and no smoothing noise on target actions
//! (Stable-Baselines3 defines it the same way).

use super::td3::Td3Config;

pub fn config(gamma: f64, tau: f64, lr: f64) -> Td3Config {
    Td3Config { gamma, tau, lr, n_critics: 1, policy_delay: 1, target_noise: 0.0, target_noise_clip: 0.0 }
}
