"""The one exception type the command line turns into a message without a traceback."""


class ShimmyError(Exception):
    """Bad input: the message names the file, the key, the value and the rule it breaks."""
