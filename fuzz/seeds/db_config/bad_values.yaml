m: 0
components: -1
centre: nowhere
cutting: {window_s: .nan, extra_key: 1}
