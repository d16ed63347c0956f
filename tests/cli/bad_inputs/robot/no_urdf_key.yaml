name: r
arm: {base_link: base_link, tool_link: palm_link}
