"""Mesa (llvmpipe) as the ground truth: builds C programs against freeglut and
runs them under Xvfb, for reference images and lit vertex colours."""
