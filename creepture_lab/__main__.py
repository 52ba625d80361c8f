from .cli.main import main

if __name__ == "__main__":  # worker processes re-import the main module: keep them out
    raise SystemExit(main())
