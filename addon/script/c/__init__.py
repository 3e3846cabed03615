"""The C front end and compiler: preprocessing, the pycparser AST compiled to Python, and the
program that runs it within its limits."""
