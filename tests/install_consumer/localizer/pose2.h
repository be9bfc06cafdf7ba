// The consumer project's own localizer/pose2.h: hallway's installed headers include their
// siblings by file name, so this one is never reached from <hallway/localizer/...>.
#error "the consumer's own localizer/pose2.h was included in place of hallway's"
