"""quatray.SceneError and quatray.SceneWarning (the C++ side raises SceneError too: it
imports this module)."""


class SceneError(ValueError):
    """A scene that cannot be loaded or drawn.

    ``messages`` holds every problem, one string each, in the command line's form:
    ``FILE:LINE:COL: error: ...`` for a file or text (with ``note:`` lines), and
    ``KEY.PATH: error: ...`` (such as ``nodes[2].rotate.angle``) for a dictionary.
    """

    def __init__(self, messages):
        self.messages = list(messages)
        super().__init__("\n".join(self.messages))


class SceneWarning(UserWarning):
    """A problem that does not stop a scene loading or rendering, given to warnings.warn:
    the line the command line prints on stderr (``FILE: warning: ...``, such as skin
    weights that do not sum to 1 or morph targets not drawn, or ``FILE:LINE:COL: warning:
    labels[2] ...`` for a label that could not be drawn; a key path for a dictionary)."""
