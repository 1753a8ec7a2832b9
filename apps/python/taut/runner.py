"""taut.Runner: the lifelong receding-horizon runner (taut run), stepped from Python."""
import os

import numpy as np

from . import _taut


def _errands(errands):
    """A task's errands as a (k, 2) int array; a single (x, y) is a one-errand task."""
    a = np.asarray(errands)
    if a.ndim == 1 and a.shape[0] == 2:
        a = a.reshape(1, 2)
    return a


class Runner:
    """A lifelong run: agents serve tasks that arrive from Python while they move.

        runner = taut.Runner(grid, agents=starts, config="lifelong", seed=0)
        runner.add_task([(3, 4), (10, 2)])          # errands, visited in order
        events = runner.step(5)                      # executes 5 steps
        runner.positions                             # (N, 2) float64: x, y now

    Each window of the config's [runner] table is planned by its pipeline (windowed PiBT-8,
    string pulling and SIPP for "lifelong") and executed step by step; what is reported is what
    was executed. config: a bundled lifelong config's name ("lifelong", "lifelong4", ...) or a
    TOML path; its [tasks] table is not used (the tasks come from add_task), its [assigner]
    is. steps: the run's length (default and most: 100,000,000). seed: taut run's --seed.
    record: keep the executed trajectories for executed() (memory grows with the run).

    step(n) runs n steps and returns their events, dicts {"step", "agent", "task_id", "kind"}
    with kind "assigned" (the agent was given the task; it may be reassigned until it reaches
    the first errand, with a later "assigned" event), "errand" (it reached errand number
    "errand" of the task) or "finished" (its last errand: the task is done). "step" is the run's
    clock (steps executed) when it happened. A task added now is released at the next step and
    assigned when the next window is planned.

    The GIL is released while the runner steps; Ctrl-C raises KeyboardInterrupt and ends the
    run (a later step() raises taut.Cancelled). Errors are taut.Error subclasses."""

    def __init__(self, grid, agents, config="lifelong", seed=0, steps=None, plugin_path=(), record=True):
        from . import _config, plugin_dir, UsageError, ConfigError
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise UsageError("Runner: seed must be a non-negative integer")
        if isinstance(config, dict):
            raise ConfigError("Runner: config must be a bundled lifelong config's name or a TOML path")
        path, _, _ = _config(config)
        if isinstance(plugin_path, (str, os.PathLike)):
            plugin_path = [plugin_path]
        dirs = [os.fspath(p) for p in plugin_path] + [plugin_dir()]
        self._r = _taut._Runner(grid, np.asarray(agents), path, seed,
                                100_000_000 if steps is None else int(steps), dirs, bool(record))
        self._ids = []
        self._map = getattr(grid, "path", "")

    def add_task(self, errands, task_id=None):
        """Adds a task: its errands ((k, 2) of (x, y), visited in order; a single (x, y) is one),
        free cells a robot can reach (taut.InputError otherwise). task_id (any object) names it in
        the events; default: its number in add order."""
        rid = self._r.add_task(_errands(errands))
        self._ids.append(rid if task_id is None else task_id)
        return self._ids[-1]

    def step(self, n=1):
        """Executes n steps; returns their events (list of dicts, see the class)."""
        events = self._r.step(int(n))
        for e in events:
            e["task_id"] = self._ids[e["task_id"]]
        return events

    def run(self, steps, tasks=None):
        """Executes `steps` steps with tasks arriving from Python; returns the events.

        tasks: None; a callable, called as tasks(runner) before every step, returning None or an
        iterable of tasks (errands each) to add; or an iterable of tasks, from which a task is
        drawn whenever fewer tasks are open (added and not finished) than there are agents."""
        events = []
        source = None if tasks is None or callable(tasks) else iter(tasks)
        agents = len(self.positions)
        for _ in range(int(steps)):
            if callable(tasks):
                for t in tasks(self) or ():
                    self.add_task(t)
            elif source is not None:
                while self.open_tasks < agents:
                    t = next(source, None)
                    if t is None:
                        source = None
                        break
                    self.add_task(t)
            events.extend(self.step(1))
        return events

    @property
    def positions(self):
        """(N, 2) float64 array: each agent's executed position (x, y), cells, after the last step."""
        return self._r.positions

    @property
    def tasks_finished(self):
        return self._r.stats["tasks_finished"]

    @property
    def stats(self):
        """The run's counters (steps, tasks_released, tasks_finished, errands_finished, replans,
        ...), planning_ms, cpu_ms and stage_ms (per pipeline stage)."""
        return self._r.stats

    @property
    def time(self):
        """Steps executed so far."""
        return self._r.time

    @property
    def open_tasks(self):
        """Tasks added and not finished."""
        return self._r.open_tasks

    @property
    def grid(self):
        return self._r.grid

    @property
    def radius(self):
        return self._r.radius

    def executed(self):
        """The executed motion as a taut.Plan on the run's grid (taut.validate it, save it): every
        executed step once the run has ended (close() or its last step), else up to the last
        planned window."""
        return self._r.executed(self._map)

    def close(self):
        """Ends the run (at the next step boundary); executed() then holds every step."""
        self._r.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        return "<taut.Runner %d agents, %d steps, %d tasks finished>" % (
            len(self.positions), self.time, self.tasks_finished)
