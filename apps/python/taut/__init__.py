"""taut from Python: grids, scenarios, planning through a pipeline, plan files.

    import taut
    grid = taut.load_map("maps/Berlin_1_256.map")           # or a ROS map_server .yaml
    starts, goals = taut.load_scenario("maps/Berlin_1_256-random-20.scen", agents=100)
    plan = taut.plan(grid, starts, goals, config="default", seed=0)
    assert taut.validate(plan, grid).ok

Every error of the C++ side is a taut.Error subclass (InputError, ConfigError,
PluginError, UsageError, TimeLimit, Cancelled, ...) with the same one-line
message `taut` prints; `.code` is the exit code the command line would give.
Planning releases the GIL; Ctrl-C during it raises KeyboardInterrupt.
"""
import copy
import math
import os
import tomllib

import numpy as np

from . import _paths
from ._taut import (Cancelled, ConfigError, Error, Grid, InputError, InternalError, InvalidPlan,
                    NoSolution, OutOfMemory, Plan, PluginError, TimeLimit, UsageError, Validation,
                    __version__, largest_component, load_map, load_plan, load_scenario, random_query)
from . import _taut
from . import testing
from .runner import Runner

__all__ = ["Error", "InputError", "ConfigError", "PluginError", "UsageError", "TimeLimit", "Cancelled",
           "OutOfMemory", "NoSolution", "InvalidPlan", "InternalError", "Grid", "Plan", "Validation",
           "load_map", "load_scenario", "load_plan", "plan", "validate", "Runner", "random_query",
           "largest_component", "configs", "plugin_dir",
           "data_dir"]

_HERE = os.path.dirname(os.path.abspath(__file__))


def plugin_dir():
    """The bundled plugin folder (searched after plugin_path and TAUT_PLUGIN_PATH)."""
    return os.path.normpath(os.path.join(_HERE, _paths.PLUGIN_DIR))


def data_dir():
    """The bundled data folder: configs/ and maps/."""
    return os.path.normpath(os.path.join(_HERE, _paths.DATA_DIR))


def configs():
    """The names of the bundled pipeline configs ("default", "raw", ...)."""
    folder = os.path.join(data_dir(), "configs")
    return sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".toml"))


def _toml_value(v, where):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        out = '"'
        for c in v:
            if c in '"\\':
                out += "\\" + c
            elif ord(c) < 0x20:
                out += "\\u%04x" % ord(c)
            else:
                out += c
        return out + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x, where) for x in v) + "]"
    raise ConfigError("config%s: a %s cannot be written as TOML" % (where, type(v).__name__))


def _key(k):
    k = str(k)
    return k if k and all(c.isalnum() or c in "-_" for c in k) else _toml_value(k, "")


def _toml(config):
    """A dict with the TOML's structure ({"pipeline": {...}, "generator": {...}}) as TOML text."""
    top, tables = [], []

    def table(path, d):
        lines, subs = [], []
        for k, v in d.items():
            if isinstance(v, dict):
                subs.append((path + [_key(k)], v))
            else:
                lines.append("%s = %s" % (_key(k), _toml_value(v, "." + ".".join(path + [str(k)]))))
        if path:
            tables.append("[%s]" % ".".join(path))
        (tables if path else top).extend(lines)
        for p, sub in subs:
            table(p, sub)

    if not isinstance(config, dict):
        raise ConfigError("config: expected a dict of tables")
    table([], config)
    return "\n".join(top + tables) + "\n"


def _config(config):
    """(text or path, is_path, source) for a config name, path or dict."""
    if isinstance(config, dict):
        return _toml(config), False, "<config dict>"
    config = os.fspath(config)
    if os.sep in config or config.endswith(".toml"):
        return config, True, config
    path = os.path.join(data_dir(), "configs", config + ".toml")
    if not os.path.exists(path):
        raise ConfigError("config '%s': no such bundled config (one of: %s), and not a path"
                          % (config, ", ".join(configs())))
    return path, True, path


def _with_python_stages(text, is_path, resolver, smoother):
    """The config's TOML with the Python stages: a last stage "python_resolver" (resolver), the
    stage "smoother" of type "python_smoother" in the place of the config's, or after its first
    stage when it has none (smoother). "" if the config does not parse: the C++ side then reports
    the config's own error."""
    try:
        if is_path:
            with open(text, "rb") as f:
                d = tomllib.load(f)
        else:
            d = tomllib.loads(text)
    except (OSError, tomllib.TOMLDecodeError):
        return ""
    d = copy.deepcopy(d)
    pipeline = d.setdefault("pipeline", {})
    stages = list(pipeline.get("stages", []))
    if not isinstance(stages, list):
        return ""
    if smoother:
        if "smoother" not in stages:
            stages.insert(1 if stages else 0, "smoother")
        d["smoother"] = {"type": "python_smoother"}
    if resolver:
        stages.append("python_resolver")
        d["python_resolver"] = {"type": "python_resolver"}
    pipeline["stages"] = stages
    return _toml(d)


def validate(plan, grid=None, radius=None):
    """The exact continuous-time disk check (taut validate) -> taut.Validation (ok, collisions,
    obstacle_hits). plan: a taut.Plan (grid defaults to the plan's; radius overrides its agents'),
    or a list of (k, 3) arrays of t, x, y (grid needed; radius a number or one per trajectory),
    as a resolver written in Python checks its work."""
    if isinstance(plan, Plan):
        return _taut._validate(plan, grid, radius)
    if grid is None or radius is None:
        raise UsageError("validate: trajectories need grid= and radius=")
    plan = list(plan)
    try:
        radii = np.broadcast_to(np.asarray(radius, dtype=float), (len(plan),))
    except ValueError:
        raise InputError("validate: radius must be a number or one per trajectory") from None
    return _taut._validate_trajectories(grid, plan, radii)


def plan(grid, starts, goals, config="default", radius=None, time_limit=None, seed=0, plugin_path=(),
         resolver=None, resolver_params=None, smoother=None, smoother_params=None):
    """Plans starts -> goals ((N, 2) arrays, or lists, of (x, y)) on grid through a pipeline.

    config: a bundled config's name ("default", "raw", "exact_smooth", ...), a TOML path, or a dict
    with the TOML's structure. radius and time_limit override the pipeline's; seed is taut plan's
    --seed. Returns a taut.Plan (solved False when the generator found no solution or the plan
    failed validation); raises taut.Error subclasses for everything else (TimeLimit past the
    deadline). plugin_path: extra plugin folders, searched first (then the bundled folder,
    then TAUT_PLUGIN_PATH).

    resolver: a conflict resolver written in Python, run after the config's stages (use
    config="smooth" for PiBT-8 and string pulling without SIPP): an object with resolve(problem,
    plan, deadline) and optionally configure(params) (called with resolver_params, default {}).
    problem has grid, starts, goals and radii; plan has raw ((T+1, N, 2)) and trajectories (list
    of (k, 3) arrays of t, x, y); deadline is the seconds left. resolve returns the repaired
    trajectories (a list of (k, 3) arrays) or None to keep them; taut's validator then checks the
    plan as it checks any stage's, and a Python exception in it is a taut.PluginError.

    smoother: a smoother written in Python, in the place of the config's stage "smoother" (after
    the generator when it has none): an object with smooth(problem, plan, deadline), the same
    arguments and answer as resolve, and optionally configure(params) (smoother_params)."""
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise UsageError("plan: seed must be a non-negative integer")
    if isinstance(plugin_path, (str, os.PathLike)):
        plugin_path = [plugin_path]
    text, is_path, source = _config(config)
    starts, goals = np.asarray(starts), np.asarray(goals)
    dirs = [os.fspath(p) for p in plugin_path] + [plugin_dir()]
    with_python = ("" if resolver is None and smoother is None
                   else _with_python_stages(text, is_path, resolver is not None, smoother is not None))
    params = {} if resolver_params is None else dict(resolver_params)
    sparams = {} if smoother_params is None else dict(smoother_params)
    return _taut._plan(grid, starts, goals, text, is_path, source,
                       None if radius is None else float(radius),
                       None if time_limit is None else float(time_limit), seed, dirs,
                       resolver, params, smoother, sparams, with_python, getattr(grid, "path", ""))
