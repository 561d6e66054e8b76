"""Scene.from_dict: a dictionary written as JSON text for the scene loader, one value a
line, and the loader's FILE:LINE:COL messages turned back into key paths.

Every line of the text holds at most one key or list item, so a line number says which
value a message is about: line 7 of

    {
      "nodes": [
        {
          "name": "arm",
          "rotate": {
            "axis": [
              0, ...

is ``nodes[0].rotate.axis[0]``. The loader reads the text exactly as it reads a file, so
a dictionary means what the same YAML means."""

import json
import math
import re

_NAME = "<dict>"


def _plain(value):
    """Python and NumPy values as the JSON types they stand for."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return value.tolist()  # numpy arrays and scalars
    if isinstance(value, tuple):
        return list(value)
    return value


def _scalar(value, path):
    if value is None or isinstance(value, bool):
        return json.dumps(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        # repr reads back as the same double; the loader reports a value that is not finite.
        return repr(value) if math.isfinite(value) else json.dumps(str(value))
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    raise TypeError(f"{path or 'the scene'}: {type(value).__name__} is not a scene value "
                    "(dict, list, str, number, bool or None)")


def scene_text(d):
    """(text, key_lines): `d` as JSON text, and each line's key path (index 0: line 1)."""
    lines, paths = [], []

    def emit(text, path):
        lines.append(text)
        paths.append(path)

    def write(value, path, indent, prefix, last):
        value = _plain(value)
        comma = "" if last else ","
        pad = "  " * indent
        if isinstance(value, dict):
            emit(f"{pad}{prefix}{{", path)
            items = list(value.items())
            for k, (key, item) in enumerate(items):
                if not isinstance(key, str):
                    raise TypeError(f"{path or 'the scene'}: keys must be strings, not {key!r}")
                child = f"{path}.{key}" if path else key
                write(item, child, indent + 1, json.dumps(key, ensure_ascii=False) + ": ",
                      k == len(items) - 1)
            emit(f"{pad}}}{comma}", path)
        elif isinstance(value, list):
            emit(f"{pad}{prefix}[", path)
            for k, item in enumerate(value):
                write(item, f"{path}[{k}]", indent + 1, "", k == len(value) - 1)
            emit(f"{pad}]{comma}", path)
        else:
            emit(f"{pad}{prefix}{_scalar(value, path)}{comma}", path)

    if not isinstance(_plain(d), dict):
        raise TypeError(f"a scene is a dict, not {type(d).__name__}")
    write(d, "", 0, "", True)
    return "\n".join(lines) + "\n", paths


_LOCATION = re.compile(r"^" + re.escape(_NAME) + r":(\d+):(\d+): ")


def key_path_messages(messages, key_lines):
    """`<dict>:LINE:COL: error: ...` as `KEY.PATH: error: ...` (the whole dict: `<dict>`)."""
    out = []
    for message in messages:
        lines = []
        for line in message.split("\n"):
            m = _LOCATION.match(line)
            if m and 1 <= int(m.group(1)) <= len(key_lines):
                path = key_lines[int(m.group(1)) - 1] or _NAME
                line = f"{path}: {line[m.end():]}"
            lines.append(line)
        out.append("\n".join(lines))
    return out
