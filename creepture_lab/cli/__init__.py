"""The command line, ``creepture-lab`` (``main``): one of the package's two faces. It uses
only the public API (``creepture_lab.__all__``), and starts the lab (``creepture_lab.lab``).
"""
