"""``ratatouille replay BAG``: placeholder replaced below."""
def add_subcommand(sub):
    pass
