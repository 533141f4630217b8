"""ghostball.env: seeded episodes are deterministic, the spaces describe what step() takes and
returns, and the reward follows the game's end."""

import ghostball
import numpy as np
import pytest
from ghostball.env import EightBallEnv, NineBallEnv


def episode(env, seed, policy_seed=1):
    """(observations, rewards) of one episode where greedy decides for the agent."""
    agent = ghostball.player("greedy", seed=policy_seed)
    obs, info = env.reset(seed=seed)
    trace, rewards = [obs], []
    for _ in range(300):
        state = ghostball.GameState.from_string(info["state"])
        obs, reward, terminated, truncated, info = env.step(agent.decide(state, noise=1.0))
        trace.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            break
    return trace, rewards, terminated


def same(a, b):
    return all(np.array_equal(x["balls"], y["balls"]) and x["turn_type"] == y["turn_type"]
               for x, y in zip(a, b)) and len(a) == len(b)


@pytest.mark.parametrize("cls", [EightBallEnv, NineBallEnv])
def test_seeded_episodes_are_deterministic(cls):
    env = cls(opponent="random", noise=1.0)
    first, rewards, done = episode(env, seed=4)
    second, rewards2, _ = episode(env, seed=4)
    other, _, _ = episode(env, seed=5)
    assert done and rewards[-1] in (1.0, -1.0)
    assert same(first, second) and rewards == rewards2
    assert not same(first, other)
    for obs in first:
        assert env.observation_space.contains(obs) or env.observation_space["balls"].contains(obs["balls"])


def test_reward_follows_the_winner():
    # The conceder gives the game up at its first turn: the agent wins, reward +1.
    env = EightBallEnv(opponent="conceder", noise=0.0)
    obs, info = env.reset(seed=1)
    assert info["agent_to_move"] and obs["turn_type"] == 4  # the agent breaks
    # A break that reaches nothing: the turn passes, and the conceder concedes.
    obs, reward, terminated, truncated, info = env.step(
        {"shot": (0, 0, 10, 0, 0.3), "cue": (0.3, 1.9)})
    assert terminated and not truncated and reward == 1.0
    with pytest.raises(RuntimeError, match="reset"):
        env.step({"shot": (0, 0, 5, 270, 7)})
    # The agent conceding loses: -1.
    env = EightBallEnv(opponent="greedy")
    env.reset(seed=2)
    _, reward, terminated, _, _ = env.step({"decision": 4})
    assert terminated and reward == -1.0


def test_sampled_actions_are_accepted_and_observations_have_their_shapes():
    env = EightBallEnv(opponent="greedy", noise=1.0, max_shots=30)
    obs, info = env.reset(seed=9)
    assert obs["balls"].shape == (16, 3) and obs["groups"].shape == (2,)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        steps += 1
        assert info["result"] in ("SR_OK", "SR_OK_LOST_TURN", "SR_BAD_PARAMS", "SR_SHOT_IMPOSSIBLE")
        if terminated or truncated:
            break
    assert steps <= 30
    assert env.render().startswith("<svg")
    with pytest.raises(ValueError, match="game"):
        ghostball.env.PoolEnv(game="snooker")
    with pytest.raises(ValueError, match="player"):
        EightBallEnv(opponent="nobody")
