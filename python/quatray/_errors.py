"""quatray.SceneError, raised by the C++ side too (it imports this module)."""


class SceneError(ValueError):
    """A scene that cannot be loaded or drawn.

    ``messages`` holds every problem, one string each, in the command line's form:
    ``FILE:LINE:COL: error: ...`` for a file or text (with ``note:`` lines), and
    ``KEY.PATH: error: ...`` (such as ``nodes[2].rotate.angle``) for a dictionary.
    """

    def __init__(self, messages):
        self.messages = list(messages)
        super().__init__("\n".join(self.messages))
