"""The exceptions of the pushcert package (docs/python.md, "Errors")."""


class PushcertError(Exception):
    """Base class of the errors the package raises itself."""


class InputError(PushcertError, ValueError):
    """Bad input: a case, scene or argument that cannot be used.

    ``path`` is the JSON path of the offending field (``"contacts[1].edge"``; for an
    argument of a function its name, such as ``"contact"`` or ``"sets[0]"``; empty for
    a document as a whole) and ``reason`` says why. ``str(error)`` is the message the
    command line prints after the file name: ``"path: reason"`` (``"reason"`` when the
    path is empty).
    """

    def __init__(self, message: str, path: str = "", reason: str = ""):
        super().__init__(message)
        self.path = path
        self.reason = reason or message


class InternalError(PushcertError, RuntimeError):
    """A result that the library's own checks reject (the plan verifier, or
    pushcert-check refusing a refutation the adversary found): a bug, reported as the
    command line's exit code 1 would be."""
