"""The GL, GLU and GLUT libraries a script calls, their display lists, declarations and shapes."""
