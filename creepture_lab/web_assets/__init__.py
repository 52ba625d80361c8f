"""Static assets of the lab (branding, texts, the standalone playback page's overlay).
Installed with the package as ``creepture_lab.web_assets``."""
