"""The networks the three agents share: an MLP actor, a Gaussian actor, a critic ensemble.

The critics of one agent (two for TD3 and SAC, one for DDPG) live in one module whose
layers are batched matrix multiplies (`baddbmm`): one kernel per layer for all
critics instead of one per critic, which is most of a small network's cost on a CPU.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import torch
from torch import nn

HIDDEN = (256, 128)  # design section 6


def mlp(inputs: int, outputs: int, hidden: Sequence[int] = HIDDEN) -> nn.Sequential:
    layers: list[nn.Module] = []
    sizes = [inputs, *hidden]
    for a, b in itertools.pairwise(sizes):
        layers += [nn.Linear(a, b), nn.ReLU()]
    layers.append(nn.Linear(sizes[-1], outputs))
    return nn.Sequential(*layers)


class Actor(nn.Module):
    """Deterministic policy: tanh output in [-1, 1]^n (TD3, DDPG)."""

    def __init__(self, obs_size: int, action_size: int, hidden: Sequence[int] = HIDDEN) -> None:
        super().__init__()
        self.net = mlp(obs_size, action_size, hidden)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return torch.tanh(self.net(obs))


class GaussianActor(nn.Module):
    """Squashed Gaussian policy (SAC): returns an action in [-1, 1]^n and its log-probability."""

    LOG_STD = (-5.0, 2.0)

    def __init__(self, obs_size: int, action_size: int, hidden: Sequence[int] = HIDDEN) -> None:
        super().__init__()
        self.trunk = mlp(obs_size, 2 * action_size, hidden)
        self.action_size = action_size

    def forward(
        self, obs: torch.Tensor, deterministic: bool = False
    ) -> tuple[torch.Tensor, torch.Tensor]:
        mean, log_std = self.trunk(obs).split(self.action_size, -1)
        if deterministic:
            return torch.tanh(mean), torch.zeros(mean.shape[0], 1)
        log_std = log_std.clamp(*self.LOG_STD)
        std = log_std.exp()
        u = mean + std * torch.randn_like(mean)
        a = torch.tanh(u)
        # log N(u; mean, std) minus the tanh Jacobian, summed over action dimensions
        logp = (-0.5 * ((u - mean) / std) ** 2 - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
        logp = logp - (2 * (math.log(2) - u - nn.functional.softplus(-2 * u))).sum(-1)
        return a, logp.unsqueeze(-1)


class CriticEnsemble(nn.Module):
    """`n` independent Q(s, a) networks evaluated together; forward returns (n, B, 1)."""

    def __init__(
        self, obs_size: int, action_size: int, n: int = 2, hidden: Sequence[int] = HIDDEN
    ) -> None:
        super().__init__()
        self.n = n
        sizes = [obs_size + action_size, *hidden, 1]
        self.weights = nn.ParameterList()
        self.biases = nn.ParameterList()
        for a, b in itertools.pairwise(sizes):
            bound = 1.0 / math.sqrt(a)  # nn.Linear's default initialisation
            self.weights.append(nn.Parameter(torch.empty(n, a, b).uniform_(-bound, bound)))
            self.biases.append(nn.Parameter(torch.empty(n, 1, b).uniform_(-bound, bound)))

    def forward(self, obs: torch.Tensor, action: torch.Tensor, first: int | None = None):
        """All critics, or only the first `first` of them (the actor loss uses Q1)."""
        k = self.n if first is None else first
        x = torch.cat([obs, action], -1).unsqueeze(0).expand(k, -1, -1)
        last = len(self.weights) - 1
        for i, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            x = torch.baddbmm(b[:k], x, w[:k])
            if i < last:
                x = torch.relu(x)
        return x


def soft_update(target: nn.Module, source: nn.Module, tau: float) -> None:
    """target <- (1 - tau) target + tau source, all parameters in one foreach call."""
    with torch.no_grad():
        torch._foreach_lerp_(list(target.parameters()), list(source.parameters()), tau)


def adam(params, lr: float) -> torch.optim.Adam:
    return torch.optim.Adam(params, lr=lr, fused=True)
