# The GUI (issue: the drawing application) lands here.
