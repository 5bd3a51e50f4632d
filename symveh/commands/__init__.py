"""Further ``symveh`` commands, one module each.

Every module here defines ``register(sub, parents)``, which adds its
subcommand(s) to the parser; :func:`symveh.cli.build_parser` imports them all in
name order.  A command's function takes the parsed arguments and returns the
exit status; it raises :class:`symveh.SymvehError` for bad input.
"""
