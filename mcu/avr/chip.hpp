// Register names of the two chips the family runs on, so the backend's
// code is written once. The ATmega128 uses USART0 for the Dynamixel bus.
//
//              ATmega8                     ATmega128
// tick timer   Timer0 overflow, /64        Timer2 overflow, /64
// delay timer  Timer2 compare, /32         Timer0 compare, /32
// PWM          Timer1 OC1A PB1, OC1B PB2   Timer1 OC1A PB5, OC1B PB6
// RX bottom    SPM ready vector            SPM ready vector (never enabled)
#pragma once
#include <avr/io.h>

#if defined(__AVR_ATmega8__)
#define MCU_UCSRA UCSRA
#define MCU_UCSRB UCSRB
#define MCU_UBRRL UBRRL
#define MCU_UBRRH UBRRH
#define MCU_UDR UDR
#define MCU_U2X U2X
#define MCU_TXC TXC
#define MCU_FE FE
#define MCU_DOR DOR
#define MCU_RXEN RXEN
#define MCU_TXEN TXEN
#define MCU_RXCIE RXCIE
#define MCU_TXCIE TXCIE
#define MCU_UDRIE UDRIE
#define MCU_UART_RX_VECTOR USART_RXC_vect
#define MCU_UART_UDRE_VECTOR USART_UDRE_vect
#define MCU_UART_TX_VECTOR USART_TXC_vect
// Never raised (SPMIE stays 0): the receive interrupt's bottom half.
#define MCU_UART_BOTTOM_VECTOR SPM_RDY_vect
// Timer0 (8-bit, overflow only): the tick. /64 = 4 us a count (/256 at 250 Hz).
#define MCU_TICK_TCNT TCNT0
#define MCU_TICK_START(prescaler) (TCCR0 = (prescaler) == 256 ? (1 << CS02) : (1 << CS01) | (1 << CS00))
#define MCU_TICK_IRQ_ON() (TIMSK |= (1 << TOIE0))
#define MCU_TICK_VECTOR TIMER0_OVF_vect
// Timer2 (8-bit, CTC): the return delay. /32 = 2 us a count.
#define MCU_DELAY_TCNT TCNT2
#define MCU_DELAY_OCR OCR2
#define MCU_DELAY_START() (TCCR2 = (1 << WGM21) | (1 << CS21) | (1 << CS20))
#define MCU_DELAY_STOP() (TCCR2 = 0)
#define MCU_DELAY_CLEAR_FLAG() (TIFR = (1 << OCF2))
#define MCU_DELAY_IRQ_ON() (TIMSK |= (1 << OCIE2))
#define MCU_DELAY_IRQ_OFF() (TIMSK &= static_cast<uint8_t>(~(1 << OCIE2)))
#define MCU_DELAY_VECTOR TIMER2_COMP_vect
#define MCU_DELAY_TCCR TCCR2  // MCU_DELAY_STOP's, MCU_DELAY_IRQ_OFF's: for assembly
#define MCU_DELAY_OCIE OCIE2
#define MCU_PWM_DDR DDRB
#define MCU_PWM_PORT PORTB
#define MCU_PWM_A_BIT 1
#define MCU_PWM_B_BIT 2
#define MCU_RESET_FLAGS MCUCSR
#elif defined(__AVR_ATmega128__)
#define MCU_UCSRA UCSR0A
#define MCU_UCSRB UCSR0B
#define MCU_UBRRL UBRR0L
#define MCU_UBRRH UBRR0H
#define MCU_UDR UDR0
#define MCU_U2X U2X0
#define MCU_TXC TXC0
#define MCU_FE FE0
#define MCU_DOR DOR0
#define MCU_RXEN RXEN0
#define MCU_TXEN TXEN0
#define MCU_RXCIE RXCIE0
#define MCU_TXCIE TXCIE0
#define MCU_UDRIE UDRIE0
#define MCU_UART_RX_VECTOR USART0_RX_vect
#define MCU_UART_UDRE_VECTOR USART0_UDRE_vect
#define MCU_UART_TX_VECTOR USART0_TX_vect
#define MCU_UART_BOTTOM_VECTOR SPM_READY_vect
#define MCU_TICK_TCNT TCNT2
#define MCU_TICK_START(prescaler) (TCCR2 = (prescaler) == 256 ? (1 << CS22) : (1 << CS21) | (1 << CS20))
#define MCU_TICK_IRQ_ON() (TIMSK |= (1 << TOIE2))
#define MCU_TICK_VECTOR TIMER2_OVF_vect
#define MCU_DELAY_TCNT TCNT0
#define MCU_DELAY_OCR OCR0
#define MCU_DELAY_START() (TCCR0 = (1 << WGM01) | (1 << CS01) | (1 << CS00))
#define MCU_DELAY_STOP() (TCCR0 = 0)
#define MCU_DELAY_CLEAR_FLAG() (TIFR = (1 << OCF0))
#define MCU_DELAY_IRQ_ON() (TIMSK |= (1 << OCIE0))
#define MCU_DELAY_IRQ_OFF() (TIMSK &= static_cast<uint8_t>(~(1 << OCIE0)))
#define MCU_DELAY_TCCR TCCR0
#define MCU_DELAY_OCIE OCIE0
#define MCU_DELAY_VECTOR TIMER0_COMP_vect
#define MCU_PWM_DDR DDRB
#define MCU_PWM_PORT PORTB
#define MCU_PWM_A_BIT 5
#define MCU_PWM_B_BIT 6
#define MCU_RESET_FLAGS MCUCSR
#else
#error "mcu/avr: no register map for this MCU"
#endif

static_assert(F_CPU == 16000000UL, "the timer settings assume 16 MHz");
