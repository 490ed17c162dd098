"""tether_flutter: damping of response histories, automated flutter searches and linear
typical-section flutter (Theodorsen, Possio). The command line is tools/flutter/tether-flutter;
tutorials import this package through a symbolic link in their folder (see README.md)."""
