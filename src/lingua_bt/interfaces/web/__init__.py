"""The live web viewer (``lingua serve``): a Starlette app over one ticking session."""
