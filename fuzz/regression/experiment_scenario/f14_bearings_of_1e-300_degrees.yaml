cameras: {sigma_deg: 1e-300}
