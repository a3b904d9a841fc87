from splt_bench.cli import app

app()
