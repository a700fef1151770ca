# expect 2: breakage.orientation: 'sideways' is not allowed (one of: split along)
breakage: {orientation: sideways}
