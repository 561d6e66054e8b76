"""quatray from Python: scenes rendered into NumPy arrays and explained as data.

    import quatray
    scene = quatray.load("scenes/hierarchy.yaml", set={"shoulder": 30})
    image = scene.render()            # (H, W, 4) uint8, the pixels `quatray render` writes
    poses = scene.explain(time=0.5)   # what `quatray explain --json` prints, as a dict
    vertices, triangles = scene.export()

Every call goes through the code the command line runs (docs/python.md).
"""

import json as _json
import os as _os
import sys as _sys
import warnings as _warnings

from . import _quatray
from ._dict_text import scene_text as _scene_text, key_path_messages as _key_path_messages
from ._errors import SceneError, SceneWarning

__all__ = ["Scene", "SceneError", "SceneWarning", "load", "loads"]

_PACKAGE = _os.path.dirname(_os.path.abspath(__file__)) + _os.sep


def _set_text(name, value):
    """One --set NAME=VALUE, the value written so that it reads back as the same double."""
    if isinstance(value, bool):
        raise TypeError(f"parameter {name!r}: a number or a list of numbers, not {value!r}")
    try:
        numbers = [float(v) for v in value]
        return f"{name}=[{', '.join(repr(v) for v in numbers)}]"
    except TypeError:
        return f"{name}={float(value)!r}"


def _warn(messages):
    """Each message as warnings.warn(SceneWarning), attributed to the first caller outside
    this package (the user's line, whichever of load, set or render warned)."""
    if not messages:
        return
    level, frame = 2, _sys._getframe(1)
    while frame is not None and frame.f_code.co_filename.startswith(_PACKAGE):
        level, frame = level + 1, frame.f_back
    for message in messages:
        _warnings.warn(SceneWarning(message), stacklevel=level)


class Scene:
    """A loaded scene. Build one with quatray.load, quatray.loads or Scene.from_dict."""

    def __init__(self, load, sets=(), lang=None, allow=(), key_lines=None):
        # `load(sets, lang, allow)` makes the C++ handle; kept so that set() can load again
        # with new values, as `quatray render --set` would.
        self._load = load
        self._sets = list(sets)
        self._lang = lang or ""
        self._allow = [str(a) for a in allow]
        self._key_lines = key_lines
        self._handle = self._make_handle(self._sets)

    def _messages(self, messages):
        """The C++ side's lines, with key paths for a dictionary's."""
        if self._key_lines is None:
            return list(messages)
        return _key_path_messages(messages, self._key_lines)

    def _make_handle(self, sets):
        try:
            handle, warnings = self._load(sets, self._lang, self._allow)
        except SceneError as e:
            if self._key_lines is None:
                raise
            raise SceneError(self._messages(e.messages)) from None
        _warn(self._messages(warnings))
        return handle

    @classmethod
    def from_dict(cls, d, set=None, lang=None, allow=()):
        """A scene from a dictionary of the YAML's structure (docs/scene-format.md).

        Errors name key paths such as ``nodes[2].rotate.angle``."""
        text, key_lines = _scene_text(d)
        return cls(lambda sets, lang_, allow_: _quatray.loads(text, "<dict>", sets, lang_, allow_),
                   _sets_of(set), lang, allow, key_lines)

    @property
    def name(self):
        return self._handle.name

    @property
    def fps(self):
        return self._handle.fps

    @property
    def duration(self):
        return self._handle.duration

    @property
    def params(self):
        """The scene's parameters, {name: value}: a float, or a list for a vector."""
        return {p["name"]: (list(p["value"]) if p["vector"] else p["value"][0])
                for p in self._handle.params}

    @property
    def param_info(self):
        """Each parameter's value, min, max, step and label, in file order."""
        return [dict(p) for p in self._handle.params]

    def set(self, **values):
        """New parameter values (as --set NAME=VALUE): the scene is loaded again with them.
        Raises ValueError for a name the scene does not have or a value out of range."""
        sets = self._sets + [_set_text(name, value) for name, value in values.items()]
        self._handle = self._make_handle(sets)
        self._sets = sets
        return self

    def render(self, time=None, width=None, height=None, samples=None, alpha=None,
               labels=True, linear=False):
        """The image at `time` seconds (default: the scene's output.time, as the command line).

        Returns (H, W, 4) uint8 sRGB, the values `quatray render` writes to a PNG (A = 255
        without alpha), or with linear=True float32 linear RGB (RGBA premultiplied with
        alpha), as an EXR holds it. Ctrl-C stops it between tiles (KeyboardInterrupt)."""
        image, warnings = self._handle.render(time, width, height, samples, alpha, labels,
                                              linear)
        _warn(self._messages(warnings))
        return image

    def render_png(self, time=None, width=None, height=None, samples=None, alpha=None,
                   labels=True):
        """The PNG file's bytes that `quatray render` would write."""
        png, warnings = self._handle.render_png(time, width, height, samples, alpha, labels)
        _warn(self._messages(warnings))
        return png

    def animate(self, times, **render_options):
        """An iterator of images, one per time in `times` (render's options apply)."""
        for t in times:
            yield self.render(time=t, **render_options)

    def explain(self, time=None):
        """Every node's rotation (local and world: q, axis, angle, matrix), its position and
        the labels' texts: what `quatray explain --json` prints, as a dict."""
        return _json.loads(self._handle.explain_json(time))

    def export(self, time=None):
        """The scene as one world-space triangle mesh, as `quatray export` writes it:
        (vertices float64 (N, 3), triangles int64 (M, 3))."""
        return self._handle.export(time)

    def _repr_png_(self):
        return self.render_png()

    def __repr__(self):
        return f"<quatray.Scene {self.name!r}>"


def _sets_of(values):
    return [_set_text(name, value) for name, value in (values or {}).items()]


def load(path, set=None, lang=None, allow=()):
    """The scene file at `path` (YAML or JSON; a .gltf or .glb model gets a quick-look scene).

    `set`: {name: value} for the scene's parameters; `lang`: the labels' language;
    `allow`: folders besides the scene's own that it may read files from."""
    path = str(path)
    return Scene(lambda sets, lang_, allow_: _quatray.load(path, sets, lang_, allow_),
                 _sets_of(set), lang, allow)


def loads(text, set=None, lang=None, allow=(), path="<string>"):
    """A scene from YAML or JSON text; `path` names it in messages and is where its
    relative file names start from."""
    return Scene(lambda sets, lang_, allow_: _quatray.loads(text, path, sets, lang_, allow_),
                 _sets_of(set), lang, allow)
